#pragma once
// The simulator's progress: step, simulated time, particle-steps/s and ETA,
// once a second on a terminal, every `log_every` seconds into a log.
#include <cstdint>

#include "granvdw/status_line.hpp"

namespace granvdw {

class Progress {
 public:
  Progress(std::int64_t first, std::int64_t last, std::size_t particles, bool enabled, double log_every = 0);
  void update(std::int64_t step, double sim_time);
  void finish() { line_.finish(); }
  double particle_steps_per_second(std::int64_t step) const;
  double elapsed() const { return line_.elapsed(); }

 private:
  std::int64_t first_, last_;
  std::size_t n_;
  StatusLine line_;
};

}  // namespace granvdw
