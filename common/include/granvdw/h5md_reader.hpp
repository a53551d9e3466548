#pragma once
// Reads particle frames from any H5MD 1.1 file (ours or another program's).
// Errors name the file, the dataset and the frame at fault.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "granvdw/box.hpp"
#include "granvdw/hdf5.hpp"

namespace granvdw {

struct Series {
  std::vector<std::int64_t> step;
  std::vector<double> time;
  std::vector<double> value;  // rows x width, row-major
  int width = 1;
};

class H5mdReader {
 public:
  explicit H5mdReader(const std::string& path, const std::string& group = "all");

  const std::string& path() const { return path_; }
  std::size_t n_particles() const { return n_; }
  // Complete frames: a truncated or unwritten last frame of a killed run is
  // dropped (see warnings()).
  std::size_t n_frames() const { return steps_.size(); }
  std::int64_t step(std::size_t frame) const { return steps_.at(frame); }
  double time(std::size_t frame) const { return times_.at(frame); }
  bool has_velocities() const { return has_velocity_; }

  // Positions in metres; throws on NaN or a particle outside the walls.
  void positions(std::size_t frame, std::vector<double>& x, std::vector<double>& y,
                 std::vector<double>& z) const;
  void velocities(std::size_t frame, std::vector<double>& vx, std::vector<double>& vy,
                  std::vector<double>& vz) const;
  // Periodic edges and the wall planes at that frame: /observables/
  // wall_position when present, else the box faces in z.
  Box box(std::size_t frame) const;
  bool has_walls() const { return !wall_steps_.empty(); }

  std::optional<double> diameter() const { return diameter_; }  // from /parameters
  std::optional<std::string> config_text() const { return config_; }
  bool has_series(const std::string& name) const;
  Series series(const std::string& name) const;
  const std::vector<std::string>& warnings() const { return warnings_; }

 private:
  void read_frame(const std::string& element, std::size_t frame, std::vector<double>& a,
                  std::vector<double>& b, std::vector<double>& c) const;
  std::string path_, group_;
  h5::Id file_;
  std::size_t n_ = 0;
  std::vector<std::int64_t> steps_;
  std::vector<double> times_;
  bool has_velocity_ = false;
  double length_scale_ = 1, velocity_scale_ = 1;
  double edges_[3] = {0, 0, 0};
  double z_origin_ = 0;
  std::vector<std::int64_t> wall_steps_;
  std::vector<double> walls_;
  std::optional<double> diameter_;
  std::optional<std::string> config_;
  std::vector<std::string> warnings_;
};

// Factor to SI for an H5MD unit string ("m", "nm", "um", "mm", "cm", "m s-1",
// ...); 1 for an absent unit (reduced units stay as they are).
double unit_scale(const std::string& unit, const std::string& where);

}  // namespace granvdw
