#include "progress.hpp"

#include <cstdio>

namespace granvdw {

FrameProgress::FrameProgress(std::size_t total, bool enabled)
    : total_(total), line_(enabled && total > 1, std::chrono::milliseconds(500)) {}

void FrameProgress::update(std::size_t done) {
  if (!line_.due(done >= total_)) return;
  const double t = elapsed();
  const double rate = t > 0 ? static_cast<double>(done) / t : 0.0;
  const double eta = rate > 0 ? static_cast<double>(total_ - done) / rate : 0.0;
  char buf[128];
  std::snprintf(buf, sizeof buf, "frame %zu/%zu  %.2f frames/s  ETA %s", done, total_, rate,
                StatusLine::hms(eta).c_str());
  line_.show(buf);
}

}  // namespace granvdw
