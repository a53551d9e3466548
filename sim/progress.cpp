#include "progress.hpp"

#include <unistd.h>

#include <cstdio>

namespace granvdw {

Progress::Progress(std::int64_t first, std::int64_t last, std::size_t particles, bool enabled)
    : first_(first), last_(last), n_(particles), enabled_(enabled && isatty(STDERR_FILENO)),
      start_(Clock::now()), last_print_(start_) {}

double Progress::elapsed() const { return std::chrono::duration<double>(Clock::now() - start_).count(); }

double Progress::particle_steps_per_second(std::int64_t step) const {
  const double t = elapsed();
  return t > 0 ? static_cast<double>(step - first_) * static_cast<double>(n_) / t : 0.0;
}

void Progress::update(std::int64_t step, double sim_time) {
  if (!enabled_) return;
  const auto now = Clock::now();
  if (now - last_print_ < std::chrono::seconds(1)) return;
  last_print_ = now;
  const double t = elapsed(), done = static_cast<double>(step - first_);
  const double eta = done > 0 ? t * static_cast<double>(last_ - step) / done : 0.0;
  const long s = static_cast<long>(eta);
  std::fprintf(stderr, "\rstep %lld/%lld (%5.1f%%)  t = %.4f s  %.3g particle-steps/s  ETA %ld:%02ld:%02ld   ",
               static_cast<long long>(step), static_cast<long long>(last_),
               100.0 * static_cast<double>(step) / static_cast<double>(last_ > 0 ? last_ : 1), sim_time,
               particle_steps_per_second(step), s / 3600, (s / 60) % 60, s % 60);
  std::fflush(stderr);
  printed_ = true;
}

void Progress::finish() {
  if (printed_) std::fprintf(stderr, "\n");
  printed_ = false;
}

}  // namespace granvdw
