#pragma once
// "frame k/n, frames/s, ETA" on one self-overwriting stderr line, at most
// twice a second, only when stderr is a terminal (so logs and tests stay clean).
#include <chrono>
#include <cstddef>

namespace granvdw {

class FrameProgress {
 public:
  FrameProgress(std::size_t total, bool enabled);
  FrameProgress(const FrameProgress&) = delete;
  FrameProgress& operator=(const FrameProgress&) = delete;
  ~FrameProgress() { finish(); }  // so that an error message starts on a line of its own
  void update(std::size_t done);  // frames finished so far
  void finish();                  // ends the line if one was printed
  double elapsed() const;         // seconds since construction

 private:
  using Clock = std::chrono::steady_clock;
  std::size_t total_;
  bool enabled_, printed_ = false;
  Clock::time_point start_, last_print_;
};

}  // namespace granvdw
