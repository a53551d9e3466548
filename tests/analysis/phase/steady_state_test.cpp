// SteadyState on series whose steady part is known by construction.
#include "phase/steady_state.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numbers>
#include <random>
#include <vector>

#include "granvdw/error.hpp"

namespace granvdw {
namespace {

struct Series {
  std::vector<std::int64_t> step;
  std::vector<double> value;
};

// n samples every 100 steps; value(s) of the fraction s in [0, 1) of the run,
// plus Gaussian noise.
Series make(std::size_t n, const std::function<double(double)>& value, double noise, std::uint64_t seed = 1) {
  Series s;
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> g(0, noise);
  for (std::size_t i = 0; i < n; ++i) {
    s.step.push_back(static_cast<std::int64_t>(100 * i));
    s.value.push_back(value(static_cast<double>(i) / static_cast<double>(n)) + g(rng));
  }
  return s;
}

SteadyState test(const Series& s, std::size_t per_cycle = 20) {
  SteadyState t(per_cycle);
  t.compute(s.step, s.value);
  return t;
}

TEST(SteadyState, NoiseAroundAConstantIsSteady) {
  // MSER's cut wanders on pure noise, but stays short on average.
  double truncated = 0;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const SteadyState t = test(make(1000, [](double) { return 5.0; }, 0.3, seed));
    EXPECT_TRUE(t.steady()) << "seed " << seed;
    EXPECT_EQ(t.batch_size(), 20u);
    EXPECT_EQ(t.batches(), 50u);
    EXPECT_NEAR(t.steady_mean(), 5.0, 4 * 0.3 / std::sqrt(500.0));
    truncated += static_cast<double>(t.truncated_batches()) / 20;
  }
  EXPECT_LT(truncated, 6);
}

TEST(SteadyState, TransientIsCutOff) {
  // Decay with time constant 5% of the run: by 30% it is e^-6 = 0.25% of
  // its start, under the noise of one batch mean (0.1 / sqrt 20 = 0.022 of 10).
  const SteadyState t = test(make(2000, [](double s) { return 1 + 10 * std::exp(-s / 0.05); }, 0.1));
  EXPECT_TRUE(t.steady());
  EXPECT_GE(t.start_step(), 100 * 2000 * 0.15);
  EXPECT_LE(t.start_step(), 100 * 2000 * 0.35);
  EXPECT_NEAR(t.steady_mean(), 1.0, 0.02);
}

TEST(SteadyState, SteadyDriftIsNotSteady) {
  // Potential energy still falling linearly by 20% over the run.
  const SteadyState t = test(make(2000, [](double s) { return -1 - 0.2 * s; }, 0.01));
  EXPECT_FALSE(t.steady());
  // The two halves of the kept part differ by the slope times half its length.
  const double kept = static_cast<double>(t.batches() - t.truncated_batches()) / static_cast<double>(t.batches());
  EXPECT_NEAR(t.drift(), -0.2 * kept / 2, 0.01);
}

TEST(SteadyState, DriftBelowTheToleranceIsSteady) {
  // Significant (50 noise widths) but only 0.25% of the mean.
  const SteadyState t = test(make(2000, [](double s) { return 100 + 0.5 * s; }, 0.01));
  EXPECT_TRUE(t.steady());
  EXPECT_GT(t.drift(), 0.1);
}

TEST(SteadyState, DriveOscillationAveragesOut) {
  // An oscillation of half the mean at exactly one drive cycle per batch.
  const SteadyState t = test(make(400, [](double s) { return 2 + std::sin(2 * std::numbers::pi * s * 20); }, 0));
  EXPECT_TRUE(t.steady());
  EXPECT_EQ(t.truncated_batches(), 0u);
  EXPECT_EQ(t.start_step(), 0);
  EXPECT_NEAR(t.drift(), 0, 1e-12);
}

TEST(SteadyState, ShortSeriesUseTwentyBatches) {
  // 200 samples with 1000 per cycle: batches of 200 / 20 = 10 samples.
  const SteadyState t = test(make(200, [](double) { return 1.0; }, 0.1), 1000);
  EXPECT_EQ(t.batch_size(), 10u);
  EXPECT_EQ(t.batches(), 20u);
  EXPECT_TRUE(t.steady());
}

TEST(SteadyState, TooShortIsNotSteady) {
  const SteadyState t = test(make(9, [](double) { return 1.0; }, 0.1));
  EXPECT_TRUE(t.too_short());
  EXPECT_FALSE(t.steady());
  EXPECT_EQ(t.start_step(), 800);
}

TEST(SteadyState, LeftoverSamplesFallAtTheStart) {
  // 1010 samples in batches of 20: the first 10 belong to no batch.
  const SteadyState t = test(make(1010, [](double) { return 1.0; }, 0));
  EXPECT_EQ(t.batches(), 50u);
  EXPECT_EQ(t.start_step(), 1000);
}

TEST(SteadyState, RejectsBadInput) {
  EXPECT_THROW(SteadyState(0), Error);
  Series s = make(100, [](double) { return 1.0; }, 0);
  s.value[3] = NAN;
  EXPECT_THROW(test(s), Error);
}

}  // namespace
}  // namespace granvdw
