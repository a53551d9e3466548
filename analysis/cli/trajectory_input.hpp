#pragma once
// What every command starts from: the trajectory opened (its warnings, e.g.
// a skipped truncated last frame, reported), the frames selected, the
// diameter settled (it is the length unit of a file in reduced units), the
// thread count applied, the input protected from being overwritten by an
// output; and the loop that loads and analyses each selected frame in turn.
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include <memory>

#include "frame.hpp"
#include "granvdw/trajectory_reader.hpp"
#include "options.hpp"
#include "pipeline.hpp"

namespace granvdw {

// The reader's options from the command line's (--group, --diameter,
// --length-unit, --walls).
ReaderOptions reader_options(const InputOptions& o);

class TrajectoryInput {
 public:
  // Throws granvdw::Error when the file cannot be read, the selection is
  // empty or no diameter is known.
  explicit TrajectoryInput(const InputOptions& options);

  const std::string& path() const { return reader_->path(); }
  const TrajectoryReader& reader() const { return *reader_; }
  const std::vector<std::size_t>& frames() const { return frames_; }  // file frame indices
  double diameter() const { return diameter_; }                       // m
  const AnalysisSettings& settings() const { return options_.settings; }

  Frame load(std::size_t index) const { return load_frame(*reader_, index, diameter_); }

  using Visitor = std::function<void(std::size_t index, const Frame&, const FrameAnalysis&)>;
  // Every selected frame in order, with a progress line; errors of the
  // analysis are rethrown naming the file and the frame.
  void analyse(const Visitor& visit) const;

 private:
  InputOptions options_;
  std::unique_ptr<TrajectoryReader> reader_;
  std::vector<std::size_t> frames_;
  double diameter_ = 0;
};

}  // namespace granvdw
