#include "trajectory_input.hpp"

#include <omp.h>

#include <cmath>
#include <cstdio>
#include <optional>

#include "frame_selection.hpp"
#include "granvdw/error.hpp"
#include "granvdw/log.hpp"
#include "granvdw/output_file.hpp"
#include "progress.hpp"

namespace granvdw {
namespace {

// --diameter, when given: also the length unit of a file in reduced units.
std::optional<double> diameter_option(const InputOptions& o) {
  if (o.diameter.empty()) return std::nullopt;
  return parse_length(o.diameter, "--diameter");
}

double settle_diameter(const TrajectoryReader& reader, const std::string& option) {
  const auto from_file = reader.diameter();
  if (reader.reduced_units()) return parse_length(option, "--diameter");  // lengths are in diameters
  if (option.empty()) {
    if (!from_file)
      fail(reader.path(),
           "no particle diameter in the file (H5MD: /parameters/particles diameter; LAMMPS dump: "
           "a radius or diameter column): give it with --diameter");
    return *from_file;
  }
  const double d = parse_length(option, "--diameter");
  if (from_file && std::abs(d - *from_file) > 1e-9 * *from_file)
    log::warn(reader.path() + ": --diameter " + option + " overrides the file's diameter " +
              std::to_string(*from_file) + " m");
  return d;
}

}  // namespace

ReaderOptions reader_options(const InputOptions& o) {
  ReaderOptions r;
  r.group = o.group;
  r.diameter = diameter_option(o);
  if (!o.length_unit.empty()) r.length_unit = o.length_unit;
  if (!o.walls.empty()) r.walls = parse_walls(o.walls, "--walls");
  return r;
}

TrajectoryInput::TrajectoryInput(const InputOptions& options)
    : options_(options), reader_(open_trajectory(options.path, reader_options(options))) {
  io::protect_input(options.path);
  log::set_quiet(options.quiet);
  if (options.threads > 0) omp_set_num_threads(options.threads);
  for (const std::string& w : reader_->warnings()) log::warn(w);
  if (reader_->n_frames() == 0) fail(path(), "no complete frame to analyse");
  try {
    frames_ = select_frames(options.frames, reader_->n_frames());
  } catch (const Error& e) {
    fail(path(), e.what());
  }
  diameter_ = settle_diameter(*reader_, options.diameter);
}

void TrajectoryInput::analyse(const Visitor& visit) const {
  FrameAnalysis analysis(options_.settings);
  FrameProgress progress(frames_.size(), !options_.quiet);
  for (std::size_t k = 0; k < frames_.size(); ++k) {
    const std::size_t index = frames_[k];
    const Frame frame = load(index);  // the reader's errors name file, dataset and frame
    try {
      analysis.compute(frame);
      visit(index, frame, analysis);
    } catch (const Error& e) {
      fail(path() + ": frame " + std::to_string(index) + " (step " + std::to_string(frame.step) + ")", e.what());
    }
    progress.update(k + 1);
  }
  progress.finish();
  const double t = progress.elapsed();
  char line[160];
  std::snprintf(line, sizeof line, "analysed %zu frame(s) of %zu particles in %.2f s (%.2f frames/s)", frames_.size(),
                reader_->n_particles(), t, t > 0 ? static_cast<double>(frames_.size()) / t : 0.0);
  log::info(line);
}

}  // namespace granvdw
