#pragma once
// "frame k/n, frames/s, ETA" twice a second on a terminal, for multi-frame work.
#include <cstddef>

#include "granvdw/status_line.hpp"

namespace granvdw {

class FrameProgress {
 public:
  FrameProgress(std::size_t total, bool enabled);
  void update(std::size_t done);  // frames finished so far
  void finish() { line_.finish(); }
  double elapsed() const { return line_.elapsed(); }

 private:
  std::size_t total_;
  StatusLine line_;
};

}  // namespace granvdw
