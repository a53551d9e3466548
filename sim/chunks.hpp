#pragma once
// How the per-step loops share particles among threads. Each thread takes one
// contiguous range of particles, and within it chunks of at most kStepChunk.
// Particles are in cell order, so a range is a region of space and a thread
// seldom reads a cache line the other one wrote in the previous loop: such
// reads cost ~200 ns each when the two cores sit on different dies (a
// core-to-core round trip of 410-480 ns measured on this project's VMs), where
// chunks dealt out round robin ran the thesis gas 1.9x slower on 2 threads.
// The ranges follow the measured times of the previous calls, since the two
// cores need not be equally fast and a plug makes some particles dearer.
// Where the ranges are cut never changes a result: every loop run this way
// writes per-particle (or per-row) outputs only.
#include <omp.h>

#include <algorithm>
#include <cstddef>
#include <vector>

#include "granvdw/parallel.hpp"

namespace granvdw {

// Each chunk pays the set-up and tails of several vector loops, hence large
// (4 % faster on cluster16 than 256 particles).
inline constexpr std::size_t kStepChunk = 1024;

class ThreadRanges {
 public:
  // Calls f(begin, end) over chunks covering [0, n), in parallel (from 2048
  // particles on); returns whether any call returned true.
  template <class F>
  bool run(std::size_t n, F&& f);

 private:
  void prepare(std::size_t n, int threads);
  void rebalance();
  std::size_t n_ = 0;
  std::vector<std::size_t> cut_;  // thread t runs [cut_[t], cut_[t + 1])
  std::vector<double> seconds_;   // of each thread in the last call
  std::vector<double> speed_;     // particles per second, averaged
};

template <class F>
bool ThreadRanges::run(std::size_t n, F&& f) {
  const int threads = n >= kMinParallel ? omp_get_max_threads() : 1;
  prepare(n, threads);
  bool any = false;
#pragma omp parallel num_threads(threads) reduction(|| : any)
  {
    const auto t = static_cast<std::size_t>(omp_get_thread_num());
    const double start = omp_get_wtime();
    for (std::size_t begin = cut_[t]; begin < cut_[t + 1]; begin += kStepChunk)
      any = f(begin, std::min(cut_[t + 1], begin + kStepChunk)) || any;
    seconds_[t] = omp_get_wtime() - start;
  }
  rebalance();
  return any;
}

}  // namespace granvdw
