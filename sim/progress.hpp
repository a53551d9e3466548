#pragma once
// One self-overwriting status line on stderr, at most once a second, only
// when stderr is a terminal.
#include <chrono>
#include <cstdint>

namespace granvdw {

class Progress {
 public:
  Progress(std::int64_t first, std::int64_t last, std::size_t particles, bool enabled);
  void update(std::int64_t step, double sim_time);
  void finish();
  double particle_steps_per_second(std::int64_t step) const;
  double elapsed() const;

 private:
  using Clock = std::chrono::steady_clock;
  std::int64_t first_, last_;
  std::size_t n_;
  bool enabled_;
  Clock::time_point start_, last_print_;
  bool printed_ = false;
};

}  // namespace granvdw
