#include "chunks.hpp"

namespace granvdw {

void ThreadRanges::prepare(std::size_t n, int threads) {
  const auto t = static_cast<std::size_t>(threads);
  if (n == n_ && cut_.size() == t + 1) return;
  n_ = n;
  cut_.resize(t + 1);
  for (std::size_t k = 0; k <= t; ++k) cut_[k] = n * k / t;
  seconds_.assign(t, 0.0);
}

// Moves the cuts halfway towards ranges that the measured per-particle times
// would finish together; halfway, so that one disturbed call (an interrupt,
// a list build) shifts little.
void ThreadRanges::rebalance() {
  const std::size_t threads = seconds_.size();
  if (threads < 2) return;
  std::vector<double> speed(threads);
  double total = 0;
  for (std::size_t t = 0; t < threads; ++t) {
    const auto count = static_cast<double>(cut_[t + 1] - cut_[t]);
    if (!(seconds_[t] > 0) || count == 0) return;  // nothing to learn from
    speed[t] = count / seconds_[t];
    total += speed[t];
  }
  double share = 0;
  for (std::size_t t = 1; t < threads; ++t) {
    share += speed[t - 1] / total;
    const double target = share * static_cast<double>(n_);
    const double cut = 0.5 * (static_cast<double>(cut_[t]) + target);
    cut_[t] = std::clamp<std::size_t>(static_cast<std::size_t>(cut) / 8 * 8, cut_[t - 1], n_);
  }
}

}  // namespace granvdw
