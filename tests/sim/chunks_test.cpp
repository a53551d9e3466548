#include "chunks.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <thread>
#include <vector>

namespace granvdw {
namespace {

// Work that costs more for the first particles, as a plug does, so that the
// ranges move between calls.
double uneven_work(std::size_t i) {
  double s = 0;
  for (std::size_t k = 0; k < (i < 3000 ? 400u : 20u); ++k) s += std::sqrt(static_cast<double>(i + k));
  return s;
}

TEST(ThreadRanges, EveryParticleOnceInChunksWhateverTheCuts) {
  const int threads = omp_get_max_threads();
  omp_set_num_threads(2);
  for (const std::size_t n : {std::size_t{0}, std::size_t{100}, kMinParallel - 1, std::size_t{5000}, std::size_t{18090}}) {
    ThreadRanges ranges;
    std::vector<int> visits(n);
    std::vector<double> sink(n);
    for (int call = 0; call < 30; ++call) {
      std::fill(visits.begin(), visits.end(), 0);
      const bool any = ranges.run(n, [&](std::size_t begin, std::size_t end) {
        EXPECT_LT(begin, end);
        EXPECT_LE(end - begin, kStepChunk);
        for (std::size_t i = begin; i < end; ++i) {
          ++visits[i];
          sink[i] = uneven_work(i);
        }
        return end == n;  // true for the last chunk only
      });
      EXPECT_EQ(any, n > 0) << "n " << n;
      for (std::size_t i = 0; i < n; ++i) ASSERT_EQ(visits[i], 1) << "n " << n << " call " << call << " particle " << i;
    }
  }
  omp_set_num_threads(threads);
}

// A thread held up in its first chunk (a core lent elsewhere for a while):
// the other one runs everything else, its own range and the rest of the
// held one's.
TEST(ThreadRanges, AThreadThatRunsOutTakesOverTheRestOfAHeldOne) {
  const int threads = omp_get_max_threads();
  omp_set_num_threads(2);
  const std::size_t n = 18090;
  ThreadRanges ranges;
  std::atomic<std::size_t> by_others{0};
  std::size_t held = 0;
  bool released = false;
  std::vector<int> visits(n, 0);
  ranges.run(n, [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i) ++visits[i];
    if (omp_get_thread_num() != 0) {
      by_others += end - begin;
    } else if (held == 0) {
      held = end - begin;
      const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(20);
      while (by_others < n - held && std::chrono::steady_clock::now() < give_up) std::this_thread::yield();
      released = by_others == n - held;
    }
    return false;
  });
  // (Thread 0 may also find nothing left when it starts.)
  EXPECT_TRUE(held > 0 ? released : by_others == n) << "the other thread ran " << by_others << " of " << n - held;
  for (std::size_t i = 0; i < n; ++i) ASSERT_EQ(visits[i], 1) << "particle " << i;
  omp_set_num_threads(threads);
}

}  // namespace
}  // namespace granvdw
