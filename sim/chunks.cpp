#include "chunks.hpp"

#include <algorithm>

namespace granvdw {

void ThreadRanges::prepare(std::size_t n, int threads) {
  const auto t = static_cast<std::size_t>(threads);
  if (n == n_ && cut_.size() == t + 1) return;
  n_ = n;
  cut_.resize(t + 1);
  for (std::size_t k = 0; k <= t; ++k) cut_[k] = n * k / t;
  seconds_.assign(t, 0.0);
  speed_.clear();
}

// Cuts the ranges in proportion to each thread's speed (particles per
// second over its range), averaged over the last ten calls or so: one call's
// time jitters by ~10 % (interrupts, a list build), and cuts chasing it would
// leave one thread waiting at every other step.
void ThreadRanges::rebalance() {
  const std::size_t threads = seconds_.size();
  if (threads < 2) return;
  if (speed_.size() != threads) speed_.assign(threads, 0.0);
  double total = 0;
  for (std::size_t t = 0; t < threads; ++t) {
    const auto count = static_cast<double>(cut_[t + 1] - cut_[t]);
    if (!(seconds_[t] > 0) || count == 0) return;  // nothing to learn from
    const double speed = count / seconds_[t];
    speed_[t] = speed_[t] > 0 ? 0.9 * speed_[t] + 0.1 * speed : speed;
    total += speed_[t];
  }
  double share = 0;
  for (std::size_t t = 1; t < threads; ++t) {
    share += speed_[t - 1] / total;
    const auto cut = static_cast<std::size_t>(share * static_cast<double>(n_)) / 8 * 8;
    cut_[t] = std::clamp(cut, cut_[t - 1], n_);
  }
}

}  // namespace granvdw
