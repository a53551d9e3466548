#pragma once
// What the analysis reads a trajectory through, whatever wrote it: frames of
// SI positions in the slab (x, y wrapped, walls in z), their steps, times and
// box. Two implementations: H5MD files (h5md_reader.hpp) and LAMMPS text
// dumps (lammps_dump_reader.hpp); open_trajectory picks one by the file's
// content, not its name.
#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "granvdw/box.hpp"

namespace granvdw {

struct Series {
  std::vector<std::int64_t> step;
  std::vector<double> time;   // s when the file gives a time unit
  std::vector<double> value;  // rows x width, row-major
  int width = 1;
};

class TrajectoryReader {
 public:
  virtual ~TrajectoryReader() = default;

  virtual const std::string& path() const = 0;
  virtual std::size_t n_particles() const = 0;
  // Complete frames: a truncated last frame of a killed run is dropped (see
  // warnings()).
  virtual std::size_t n_frames() const = 0;
  virtual std::int64_t step(std::size_t frame) const = 0;
  virtual double time(std::size_t frame) const = 0;  // s; 0 when the file tells none
  virtual bool has_velocities() const = 0;
  // Lengths were read as multiples of the given length unit (the file names
  // none): outputs then say units=reduced.
  virtual bool reduced_units() const = 0;

  // Positions in metres, x and y wrapped into [0, L); throws on NaN or a
  // particle outside the walls.
  virtual void positions(std::size_t frame, std::vector<double>& x, std::vector<double>& y,
                         std::vector<double>& z) const = 0;
  virtual void velocities(std::size_t frame, std::vector<double>& vx, std::vector<double>& vy,
                          std::vector<double>& vz) const = 0;  // m/s
  virtual Box box(std::size_t frame) const = 0;

  virtual std::optional<double> diameter() const = 0;  // m, when the file tells it
  virtual std::optional<std::string> config_text() const { return std::nullopt; }
  virtual bool has_series(const std::string&) const { return false; }
  virtual Series series(const std::string& name) const;  // /observables/NAME of an H5MD file
  virtual const std::vector<std::string>& warnings() const = 0;
};

// How to read what a file does not say.
struct ReaderOptions {
  std::string group;                   // H5MD particles group; empty: the file's only one
  std::optional<double> diameter;      // m: the length unit of a file in reduced units (--diameter)
  std::optional<std::string> length_unit;  // a dump's length unit or LAMMPS units style (--length-unit)
  std::optional<std::array<double, 2>> walls;  // z of the walls in the file's length unit (--walls)
};

enum class TrajectoryFormat { h5md, lammps_dump };

// By content: the HDF5 signature, else text (plain or gzip) whose first line
// is a LAMMPS "ITEM:". Throws naming the file for anything else.
TrajectoryFormat detect_format(const std::string& path);

std::unique_ptr<TrajectoryReader> open_trajectory(const std::string& path, const ReaderOptions& options = {});

// The check every reader makes of a frame in metres: finite, within the
// walls (by 5 % of the gap: soft contacts overlap them), then x, y wrapped.
// Errors name particle `ids[i]` (its index without ids).
void check_and_wrap(const Box& box, std::vector<double>& x, std::vector<double>& y, const std::vector<double>& z,
                    const std::string& where, const std::int64_t* ids = nullptr);

}  // namespace granvdw
