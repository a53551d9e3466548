#include "density/profile.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>
#include <vector>

#include "granvdw/error.hpp"

namespace granvdw {
namespace {

constexpr double d = 70e-6;
constexpr double lx = 160 * d, ly = 20 * d, lz = 18.5 * d;  // the thesis box

Frame empty_frame(double zlo) {
  Frame f;
  f.box = Box{lx, ly, zlo, zlo + lz};
  f.diameter = d;
  return f;
}

// n centres with x uniform in [x0, x1), y and z uniform over the box.
Frame slab_along_x(std::size_t n, double x0, double x1, double zlo, std::mt19937_64& rng) {
  Frame f = empty_frame(zlo);
  std::uniform_real_distribution<double> ux(x0, x1), uy(0, ly), uz(zlo + 0.5 * d, zlo + lz - 0.5 * d);
  for (std::size_t i = 0; i < n; ++i) {
    f.x.push_back(ux(rng));
    f.y.push_back(uy(rng));
    f.z.push_back(uz(rng));
  }
  return f;
}

// Density proportional to 1 + a cos(2 pi x / lx), by rejection sampling.
Frame cosine_along_x(std::size_t n, double a, std::mt19937_64& rng) {
  Frame f = empty_frame(0);
  std::uniform_real_distribution<double> ux(0, lx), uy(0, ly), uz(0.5 * d, lz - 0.5 * d), accept(0, 1 + a);
  while (f.size() < n) {
    const double x = ux(rng);
    if (accept(rng) >= 1 + a * std::cos(2 * std::numbers::pi * x / lx)) continue;
    f.x.push_back(x);
    f.y.push_back(uy(rng));
    f.z.push_back(uz(rng));
  }
  return f;
}

TEST(DensityProfile, SlabHasItsFillingFractionInsideAndNothingOutside) {
  // 32 bins of 5 d; a plug of phi = 0.6 fills bins 8..15. 30 frames of 17000
  // centres: 63750 per bin inside, a Poisson error of 0.4 %.
  std::mt19937_64 rng(11);
  const std::size_t n = 17000, frames = 30;
  DensityProfile profile(ProfileAxis::x, 32);
  for (std::size_t f = 0; f < frames; ++f) profile.accumulate(slab_along_x(n, 0.25 * lx, 0.5 * lx, 0.3 * d * f, rng));
  const double expected = n * (std::numbers::pi / 6) * d * d * d / (0.25 * lx * ly * lz);
  const auto phi = profile.filling_fraction();
  const auto x = profile.position();
  double worst = 0;
  for (std::size_t b = 0; b < 32; ++b) {
    if (b >= 8 && b < 16) {
      worst = std::max(worst, std::abs(phi[b] / expected - 1));
      EXPECT_NEAR(phi[b], expected, 0.02 * expected) << "bin " << b;
    } else {
      EXPECT_EQ(phi[b], 0.0) << "bin " << b;
    }
  }
  EXPECT_DOUBLE_EQ(x[8], 42.5 * d);
  std::printf("slab: phi inside %.4f expected, worst bin off by %.2f %%\n", expected, 100 * worst);
}

TEST(DensityProfile, AlongZFollowsTheMovingWalls) {
  // The same layer 4 d to 6 d above the bottom wall in frames whose walls sit
  // at different heights: the profile from the wall stays sharp.
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> uh(4 * d, 6 * d), uxy(0, ly);
  DensityProfile profile(ProfileAxis::z, 37);  // bins of d/2
  for (double zlo : {-0.4 * d, 0.0, 0.25 * d, 0.46 * d}) {
    Frame f = empty_frame(zlo);
    for (int i = 0; i < 1000; ++i) {
      f.x.push_back(uxy(rng));
      f.y.push_back(uxy(rng));
      f.z.push_back(zlo + uh(rng));
    }
    profile.accumulate(f);
  }
  const auto& counts = profile.counts();
  for (std::size_t b = 0; b < counts.size(); ++b) {
    const bool layer = b >= 8 && b < 12;
    EXPECT_EQ(counts[b] > 0, layer) << "bin " << b;
  }
}

TEST(DensityProfile, CosineModulationGivesHalfItsAmplitudeInTheFirstMode) {
  std::mt19937_64 rng(17);
  const double a = 0.4;
  const std::size_t n = 20000, frames = 10, nbins = 64;
  DensityProfile profile(ProfileAxis::x, nbins);
  for (std::size_t f = 0; f < frames; ++f) profile.accumulate(cosine_along_x(n, a, rng));
  const auto c = profile.amplitudes();
  ASSERT_EQ(c.size(), nbins / 2 + 1);
  const double t = std::numbers::pi / nbins;
  const double expected = 0.5 * a * std::sin(t) / t;
  // Per frame each component of c_1 / c_0 has a spread of 1 / sqrt(2 n).
  const double sigma = 1 / std::sqrt(2.0 * n * frames);
  EXPECT_DOUBLE_EQ(c[0], 1.0);
  EXPECT_NEAR(c[1], expected, 4 * sigma);
  EXPECT_EQ(profile.dominant_mode(), 1u);
  EXPECT_LT(c[2], 3 / std::sqrt(2.0 * n));
  std::printf("cosine a = %.2f: |c1|/c0 = %.5f, expected %.5f +- %.5f; |c2|/c0 = %.5f\n", a, c[1], expected,
              sigma, c[2]);
}

TEST(DensityProfile, UniformGasHasASmallFirstMode) {
  std::mt19937_64 rng(23);
  const std::size_t n = 20000;
  DensityProfile profile(ProfileAxis::x, 64);
  for (int f = 0; f < 10; ++f) profile.accumulate(slab_along_x(n, 0, lx, 0, rng));
  // Noise alone: per frame |c_1| / c_0 is Rayleigh distributed with mean
  // sqrt(pi / (4 n)) = 0.006 here; a plug gives of order 0.5.
  const double c1 = profile.amplitudes()[1];
  EXPECT_LT(c1, 3 / std::sqrt(2.0 * n));
  std::printf("uniform gas: |c1|/c0 = %.5f (noise mean %.5f)\n", c1, std::sqrt(std::numbers::pi / (4 * n)));
}

TEST(DensityProfile, AmplitudesIgnoreWhereThePlugSits) {
  // The same slab shifted by a whole number of bins: per-frame amplitudes are
  // identical, so their mean is too, while the accumulated profile blurs.
  std::mt19937_64 rng(29);
  const Frame here = slab_along_x(3000, 0.1 * lx, 0.3 * lx, 0, rng);
  Frame there = here;
  for (double& x : there.x) x = Box::wrap(x + 0.5 * lx, lx);
  DensityProfile one(ProfileAxis::x, 40), both(ProfileAxis::x, 40);
  one.compute(here);
  both.accumulate(here);
  both.accumulate(there);
  const auto a1 = one.amplitudes(), a2 = both.amplitudes();
  for (std::size_t k = 0; k < a1.size(); ++k) EXPECT_NEAR(a2[k], a1[k], 1e-12) << "k = " << k;
  EXPECT_GT(a1[1], 0.5);
  EXPECT_EQ(both.counts()[25], one.counts()[5]);
}

TEST(DensityProfile, RejectsBadFrames) {
  EXPECT_THROW(DensityProfile(ProfileAxis::x, 1), Error);
  DensityProfile profile(ProfileAxis::z, 10);
  Frame f = empty_frame(0);
  f.x = {d};
  f.y = {d};
  f.z = {-0.6 * d};  // below the bottom wall
  EXPECT_THROW(profile.accumulate(f), Error);
  f.z = {d};
  profile.accumulate(f);
  f.box.lx *= 2;
  EXPECT_THROW(profile.accumulate(f), Error);
  EXPECT_EQ(profile.frames(), 1u);
}

}  // namespace
}  // namespace granvdw
