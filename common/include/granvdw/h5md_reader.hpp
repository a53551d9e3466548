#pragma once
// Reads particle frames from any H5MD 1.1 file (ours or another program's).
// Errors name the file, the dataset and the frame at fault; what it cannot
// analyse (a periodic or triclinic box, an unknown unit, a missing filter, a
// wrong shape) is refused with the reason.
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "granvdw/box.hpp"
#include "granvdw/h5md_units.hpp"
#include "granvdw/hdf5.hpp"
#include "granvdw/trajectory_reader.hpp"

namespace granvdw {

class H5mdReader final : public TrajectoryReader {
 public:
  // `group`: the particles group; empty: the file's only one (several are an
  // error listing them). `length_unit`: metres per length of a file whose
  // positions carry no unit (reduced units, lengths in particle diameters);
  // such a file is refused without it. Files with a length unit ignore it.
  // `walls`: the wall planes in the file's length unit, instead of
  // /observables/wall_position or the box faces; a box periodic in z is
  // accepted then (MDAnalysis writes every box periodic).
  explicit H5mdReader(const std::string& path, const std::string& group = "",
                      std::optional<double> length_unit = {}, std::optional<std::array<double, 2>> walls = {});

  const std::string& path() const override { return path_; }
  const std::string& group() const { return group_; }
  std::size_t n_particles() const override { return n_; }
  std::size_t n_frames() const override { return steps_.size(); }
  std::int64_t step(std::size_t frame) const override { return steps_.at(frame); }
  double time(std::size_t frame) const override { return times_.at(frame); }
  bool has_velocities() const override { return has_velocity_; }
  bool reduced_units() const override { return reduced_; }  // lengths were given in units of `length_unit`

  void positions(std::size_t frame, std::vector<double>& x, std::vector<double>& y,
                 std::vector<double>& z) const override;
  void velocities(std::size_t frame, std::vector<double>& vx, std::vector<double>& vy,
                  std::vector<double>& vz) const override;
  // Periodic edges (of that frame when the box is time-dependent) and the
  // wall planes at that frame: the `walls` given, else
  // /observables/wall_position when present, else the box faces in z.
  Box box(std::size_t frame) const override;
  bool has_walls() const { return !wall_steps_.empty(); }

  std::optional<double> diameter() const override { return diameter_; }  // from /parameters, m
  std::optional<std::string> config_text() const override { return config_; }
  bool has_series(const std::string& name) const override;
  Series series(const std::string& name) const override;
  const std::vector<std::string>& warnings() const override { return warnings_; }

 private:
  // The constructor's steps, in this order.
  void open_file();
  void choose_group();
  void read_positions(std::optional<double> length_unit);
  void take_given_walls(std::optional<std::array<double, 2>> walls);
  void read_units(hid_t position_value, std::optional<double> length_unit);
  void read_velocity();
  void read_box();
  void read_walls();
  void read_parameters();
  void drop_unwritten_last_frame();
  void find_z_origin();
  void read_frame(const std::string& element, std::size_t frame, std::vector<double>& a,
                  std::vector<double>& b, std::vector<double>& c) const;
  // Length factor of a dataset: its own unit, else that of the positions.
  double length_factor(hid_t dataset, const std::string& object) const;

  std::string path_, group_, base_;
  h5::Id file_;
  std::size_t n_ = 0;
  std::vector<std::int64_t> steps_;
  std::vector<double> times_;
  bool has_velocity_ = false, reduced_ = false;
  double length_scale_ = 1, velocity_scale_ = 1;
  // Box edges, one row of 3 per entry of edge_steps_ (one row, no steps,
  // for a fixed box).
  std::vector<std::int64_t> edge_steps_;
  std::vector<double> edges_;
  double z_origin_ = 0;
  std::vector<std::int64_t> wall_steps_;
  std::vector<double> walls_;
  std::optional<std::array<double, 2>> given_walls_;  // m
  std::optional<double> diameter_;
  std::optional<std::string> config_;
  std::vector<std::string> warnings_;
};

}  // namespace granvdw
