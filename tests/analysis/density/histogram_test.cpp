#include "density/histogram.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <vector>

#include "granvdw/error.hpp"

namespace granvdw {
namespace {

TEST(Histogram, TheLastBinHoldsTheMaximumAndItsRounding) {
  // q6 = 1 (one neighbour) computed as 1 + 2e-16 or 1 - 1e-16: all in the top bin.
  Histogram h(0.0, 1.0, 100);
  h.add(std::vector<double>{1.0, std::nextafter(1.0, 2.0), std::nextafter(1.0, 0.0), 1.001});
  h.end_frame();
  EXPECT_EQ(h.counts().bins.back(), 3u);
  EXPECT_EQ(h.counts().overflow, 1u);
}

TEST(Histogram, CountsUnderAndOverflowAndKeepsFramesApart) {
  Histogram h(0.0, 1.0, 4);
  h.add(std::vector<double>{0.1, 0.3, 0.3, -0.2, 1.0, 7.0});
  h.end_frame();
  h.add(0.9);
  h.add(0.0);

  EXPECT_EQ(h.frames(), 1u);
  EXPECT_EQ(h.counts().bins, (std::vector<std::uint64_t>{1, 2, 0, 1}));  // hi itself: the last bin, closed
  EXPECT_EQ(h.counts().underflow, 1u);
  EXPECT_EQ(h.counts().overflow, 1u);
  EXPECT_EQ(h.frame_counts().bins, (std::vector<std::uint64_t>{1, 0, 0, 1}));
  EXPECT_EQ(h.frame_counts().underflow + h.frame_counts().overflow, 0u);

  h.end_frame();
  EXPECT_EQ(h.frames(), 2u);
  EXPECT_EQ(h.counts().bins, (std::vector<std::uint64_t>{2, 2, 0, 2}));
  EXPECT_EQ(h.frame_counts().in_range(), 0u);
  EXPECT_DOUBLE_EQ(h.centers()[3], 0.875);
}

TEST(Histogram, RejectsBadInput) {
  EXPECT_THROW(Histogram(1.0, 1.0, 10), Error);
  EXPECT_THROW(Histogram(0.0, 1.0, 0), Error);
  Histogram h(0.0, 1.0, 10);
  EXPECT_THROW(h.add(std::numeric_limits<double>::quiet_NaN()), Error);
}

// phi_loc of a plug and gas: a gas mode near 0 that holds most particles and
// a dense mode, off a bin centre so that the parabolic refinement matters.
class TwoModes : public ::testing::Test {
 protected:
  static constexpr double dense_mode = 0.6437, dense_width = 0.03;
  static constexpr std::size_t n_gas = 600000, n_dense = 400000;

  void SetUp() override {
    std::mt19937_64 rng(12345);
    std::normal_distribution<double> gas(0.02, 0.02), dense(dense_mode, dense_width);
    for (int frame = 0; frame < 4; ++frame) {
      for (std::size_t i = 0; i < n_gas / 4; ++i) h.add(gas(rng));
      for (std::size_t i = 0; i < n_dense / 4; ++i) h.add(dense(rng));
      h.end_frame();
    }
  }

  Histogram h{0.0, 1.0, 100};
};

TEST_F(TwoModes, DensityIntegratesToOneOverTheRange) {
  const auto p = h.density();
  double integral = 0;
  for (double v : p) integral += v * h.bin_width();
  EXPECT_NEAR(integral, 1.0, 1e-12);
  EXPECT_GT(h.counts().underflow, 0u);  // the gas mode's tail below 0
  EXPECT_EQ(h.counts().in_range() + h.counts().underflow + h.counts().overflow, n_gas + n_dense);
}

TEST_F(TwoModes, HighestPeakFindsTheDenseModeWithinATenthOfABin) {
  const auto peak = h.highest_peak(0.3, 1.0);
  ASSERT_TRUE(peak.has_value());
  // The bin centre alone would be 0.645, 0.13 bins off.
  EXPECT_NEAR(*peak, dense_mode, 0.1 * h.bin_width());
  std::printf("dense mode %.5f found at %.5f (bin width %.3f)\n", dense_mode, *peak, h.bin_width());

  const auto gas = h.highest_peak(0.0, 0.3);
  ASSERT_TRUE(gas.has_value());
  EXPECT_NEAR(*gas, 0.02, 0.5 * h.bin_width());
}

TEST_F(TwoModes, HighestPeakOfAnEmptySubRangeIsEmpty) {
  EXPECT_FALSE(h.highest_peak(0.95, 1.0).has_value());
  EXPECT_FALSE(h.highest_peak(2.0, 3.0).has_value());
}

TEST(Histogram, TheTailOfAPeakOutsideTheSubRangeIsNoPeak) {
  // Counts fall from 0 on, as a pure gas's phi_loc does: the sub-range's
  // first bin is its highest only because the peak lies below it. No dense
  // mode (the phi_pmax of 0.305 a gas once reported).
  Histogram h(0.0, 1.0, 10);
  for (int b = 0; b < 10; ++b)
    for (int k = 0; k < 10 - b; ++k) h.add(0.1 * b + 0.05);
  h.end_frame();
  EXPECT_FALSE(h.highest_peak(0.3, 1.0).has_value());
  // A maximum on the edge that stands above the bin beyond it is a peak,
  // refined by the parabola through 1, 3, 2 counts: 0.35 + 0.1 / 6.
  Histogram g(0.0, 1.0, 10);
  for (double v : {0.25, 0.35, 0.35, 0.35, 0.45, 0.45}) g.add(v);
  g.end_frame();
  EXPECT_NEAR(*g.highest_peak(0.3, 1.0), 0.35 + 0.1 / 6, 1e-12);
}

}  // namespace
}  // namespace granvdw
