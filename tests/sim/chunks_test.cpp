#include "chunks.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <cstddef>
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

}  // namespace
}  // namespace granvdw
