#include "progress.hpp"

#include <unistd.h>

#include <cstdio>

namespace granvdw {

FrameProgress::FrameProgress(std::size_t total, bool enabled)
    : total_(total),
      enabled_(enabled && total > 1 && isatty(STDERR_FILENO)),
      start_(Clock::now()),
      last_print_(start_) {}

double FrameProgress::elapsed() const { return std::chrono::duration<double>(Clock::now() - start_).count(); }

void FrameProgress::update(std::size_t done) {
  if (!enabled_) return;
  const auto now = Clock::now();
  if (now - last_print_ < std::chrono::milliseconds(500) && done < total_) return;
  last_print_ = now;
  const double t = elapsed();
  const double rate = t > 0 ? static_cast<double>(done) / t : 0.0;
  const long eta = rate > 0 ? static_cast<long>(static_cast<double>(total_ - done) / rate) : 0;
  std::fprintf(stderr, "\rframe %zu/%zu  %.2f frames/s  ETA %ld:%02ld:%02ld   ", done, total_, rate,
               eta / 3600, (eta / 60) % 60, eta % 60);
  std::fflush(stderr);
  printed_ = true;
}

void FrameProgress::finish() {
  if (printed_) std::fprintf(stderr, "\n");
  printed_ = false;
}

}  // namespace granvdw
