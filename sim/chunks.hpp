#pragma once
// How the per-step loops share particles among threads. Each thread owns one
// contiguous range of particles and works through it from the front in chunks
// of at most kStepChunk. Particles are in cell order, so a range is a region
// of space and a thread seldom reads a cache line the other one wrote in the
// previous loop: such reads are dear when the two cores sit on different dies,
// where chunks dealt out round robin made 2 threads slower than 1
// (docs/performance.md, log). The ranges follow the measured speeds of the
// previous calls, since the two cores need not be equally fast and a plug
// makes some particles dearer. What one call's jitter leaves over (an
// interrupt, a core lent elsewhere for a while) a thread that has run out
// takes from the back of the range before its own, whose particles border its
// own in space (it pays only with the other core busy: docs/performance.md).
// Who runs which chunk never changes a result: every loop run this way writes
// per-particle (or per-row) outputs only.
#include <omp.h>

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include "granvdw/parallel.hpp"

namespace granvdw {

// Each chunk pays the set-up and tails of several vector loops, hence large
// (faster than 256 particles: docs/performance.md). A range's last chunks halve
// down to kTailChunk, so that threads finish together.
inline constexpr std::size_t kStepChunk = 1024, kTailChunk = 64;

class ThreadRanges {
 public:
  // Calls f(begin, end) over chunks covering [0, n), in parallel (from 2048
  // particles on); returns whether any call returned true.
  template <class F>
  bool run(std::size_t n, F&& f);

 private:
  struct Chunk {
    std::size_t begin, end;
  };
  // What is left of a range: front in the high half, end in the low half, so
  // that owner and thief claim by one compare-and-swap. A cache line each.
  struct alignas(64) Left {
    std::atomic<std::uint64_t> word;
  };
  void prepare(std::size_t n, int threads);
  bool claim(std::size_t thread, Chunk& c);
  void rebalance();
  std::size_t n_ = 0, threads_ = 0;
  std::vector<std::size_t> cut_;  // thread t owns [cut_[t], cut_[t + 1])
  std::unique_ptr<Left[]> left_;
  std::vector<double> seconds_;    // of each thread in the last call
  std::vector<std::size_t> done_;  // particles each thread ran in the last call
  std::vector<double> speed_;      // particles per second, averaged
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
    std::size_t done = 0;
    for (Chunk c; claim(t, c); done += c.end - c.begin) any = f(c.begin, c.end) || any;
    seconds_[t] = omp_get_wtime() - start;
    done_[t] = done;
  }
  rebalance();
  return any;
}

}  // namespace granvdw
