#include "progress.hpp"

#include <cstdio>

namespace granvdw {

Progress::Progress(std::int64_t first, std::int64_t last, std::size_t particles, bool enabled, double log_every)
    : first_(first),
      last_(last),
      n_(particles),
      line_(enabled, std::chrono::seconds(1), std::chrono::milliseconds(static_cast<long long>(1000 * log_every))) {}

double Progress::particle_steps_per_second(std::int64_t step) const {
  const double t = elapsed();
  return t > 0 ? static_cast<double>(step - first_) * static_cast<double>(n_) / t : 0.0;
}

void Progress::update(std::int64_t step, double sim_time) {
  if (!line_.due()) return;
  const double done = static_cast<double>(step - first_);
  const double eta = done > 0 ? elapsed() * static_cast<double>(last_ - step) / done : 0.0;
  char buf[160];
  std::snprintf(buf, sizeof buf, "step %lld/%lld (%5.1f%%)  t = %.4f s  %.3g particle-steps/s  ETA %s",
                static_cast<long long>(step), static_cast<long long>(last_),
                100.0 * static_cast<double>(step) / static_cast<double>(last_ > 0 ? last_ : 1), sim_time,
                particle_steps_per_second(step), StatusLine::hms(eta).c_str());
  line_.show(buf);
}

}  // namespace granvdw
