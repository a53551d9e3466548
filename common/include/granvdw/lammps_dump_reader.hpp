#pragma once
// Reads LAMMPS text dumps (`dump custom` / `dump atom`, plain or gzip) as
// trajectories: an `id` column and positions as x y z, xu yu zu (unwrapped:
// wrapped into the box here), xs ys zs or xsu ysu zsu (scaled), columns in any
// order; optional vx vy vz and a uniform radius or diameter column. The box
// must be orthogonal and periodic in x and y; z is bounded by walls at the box
// bounds (f, s or m) or at the planes given. Particles are sorted by id, so
// particle i is the same one in every frame.
//
// A dump names no length unit: it comes from --length-unit, else the dump's
// ITEM: UNITS, else the lengths are reduced (LAMMPS `units lj`) and scaled
// so that the particle diameter becomes --diameter (without a diameter
// column: lengths in diameters, as an H5MD file in reduced units).
//
// The whole file is indexed on opening (frames, boxes, line counts); a frame's
// numbers are parsed when it is read. Errors name the file, the timestep and
// the line.
#include <zlib.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <type_traits>
#include <vector>

#include "granvdw/trajectory_reader.hpp"

namespace granvdw {

class LammpsDumpReader final : public TrajectoryReader {
 public:
  LammpsDumpReader(const std::string& path, const ReaderOptions& options);

  const std::string& path() const override { return path_; }
  std::size_t n_particles() const override { return n_; }
  std::size_t n_frames() const override { return frames_.size(); }
  std::int64_t step(std::size_t frame) const override { return frames_.at(frame).step; }
  double time(std::size_t frame) const override { return frames_.at(frame).time * time_scale_; }
  bool has_velocities() const override { return has_velocity_; }
  bool reduced_units() const override { return reduced_; }
  void positions(std::size_t frame, std::vector<double>& x, std::vector<double>& y,
                 std::vector<double>& z) const override;
  void velocities(std::size_t frame, std::vector<double>& vx, std::vector<double>& vy,
                  std::vector<double>& vz) const override;
  Box box(std::size_t frame) const override;
  std::optional<double> diameter() const override { return diameter_; }
  const std::vector<std::string>& warnings() const override { return warnings_; }

  // Metres per length of the dump.
  double length_scale() const { return length_scale_; }

 private:
  struct FrameIndex {
    std::int64_t step = 0;
    double time = 0;            // in the dump's time unit (ITEM: TIME), else 0
    z_off_t offset = 0;         // of the first atom line, uncompressed
    std::size_t line = 0;       // its line number
    double lo[3] = {}, hi[3] = {};  // box bounds in the dump's unit
  };
  enum class Coordinates { plain, unwrapped, scaled, scaled_unwrapped };
  struct Columns {
    int count = 0, id = -1, pos[3] = {-1, -1, -1}, vel[3] = {-1, -1, -1}, size = -1;
    Coordinates kind = Coordinates::plain;
    bool radius = false;  // `size` is a radius, not a diameter
    std::string header;   // the ATOMS line, to check later frames against
  };

  struct Cursor;  // the line being read and where it is, for messages
  // index(): the frames' headers and where their atom lines start, then
  // finish_index() with the ids, the size column and the units.
  void index(const ReaderOptions& options);
  bool read_frame_header(Cursor& c, double& time, std::optional<std::string>& style, FrameIndex& f);
  void read_box_bounds(Cursor& c, FrameIndex& f);
  void skip_atoms(Cursor& c, std::size_t n);
  void finish_index(const ReaderOptions& options, const std::optional<std::string>& style);
  void settle_units(const ReaderOptions& options, const std::optional<std::string>& style);
  Columns parse_columns(const std::string& line, const std::string& where) const;
  // Frame `k`'s rows sorted by id: columns `wanted` (dump units) into out[c];
  // the size column's value in *size_value; the sorted ids into *ids_out,
  // else checked against the first frame's.
  void read_rows(std::size_t k, const std::vector<int>& wanted, std::vector<std::vector<double>>& out,
                 double* size_value, std::vector<std::int64_t>* ids_out) const;
  std::string where(std::size_t frame) const;

  // A member, not a destructor, closes the file: a constructor that throws
  // (a bad dump) runs no destructor of its own, only its members'.
  struct GzClose {
    void operator()(gzFile f) const { gzclose(f); }
  };
  std::string path_;
  std::unique_ptr<std::remove_pointer_t<gzFile>, GzClose> file_;
  mutable std::mutex mutex_;
  std::size_t n_ = 0;
  std::vector<FrameIndex> frames_;
  Columns columns_;
  std::vector<std::int64_t> ids_;  // sorted, of the first frame
  std::optional<std::array<double, 2>> walls_;  // given, dump units
  bool reduced_ = false, has_velocity_ = false;
  double length_scale_ = 1, time_scale_ = 0, dump_diameter_ = 0;
  double size_raw_ = NAN;  // the radius or diameter column's value, as written
  std::optional<double> diameter_;
  std::vector<std::string> warnings_;
  bool warned_shrink_ = false;
};

}  // namespace granvdw
