#include "density/rdf.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "analysis/lattices.hpp"
#include "granvdw/error.hpp"

namespace granvdw {
namespace {

constexpr double d = 70e-6;

Frame empty_frame(double lx, double ly, double zlo, double lz) {
  Frame f;
  f.box = Box{lx, ly, zlo, zlo + lz};
  f.diameter = d;
  return f;
}

// Point centres, uniform and independent, over the accessible slab
// [zlo + d/2, zhi - d/2]: the ideal gas g(r) is normalised against.
Frame ideal_gas(std::size_t n, double lx, double ly, double zlo, double lz, std::mt19937_64& rng) {
  Frame f = empty_frame(lx, ly, zlo, lz);
  std::uniform_real_distribution<double> ux(0, lx), uy(0, ly),
      uz(zlo + 0.5 * d, zlo + lz - 0.5 * d);
  for (std::size_t i = 0; i < n; ++i) {
    f.x.push_back(ux(rng));
    f.y.push_back(uy(rng));
    f.z.push_back(uz(rng));
  }
  return f;
}

struct Deviation {
  double mean_g = 0;     // unweighted mean over bins
  double max_sigma = 0;  // largest |g - 1| in units of its Poisson error
};

Deviation deviation_from_one(const RadialDistribution& rdf) {
  const auto g = rdf.g();
  Deviation dev;
  for (std::size_t b = 0; b < g.size(); ++b) {
    dev.mean_g += g[b] / static_cast<double>(g.size());
    const double sigma = g[b] / std::sqrt(static_cast<double>(rdf.pair_counts()[b]));
    dev.max_sigma = std::max(dev.max_sigma, std::abs(g[b] - 1) / sigma);
  }
  return dev;
}

TEST(RadialDistribution, IdealGasInTheSlabIsOne) {
  // Without the wall correction the outer bins would read 1 - r/(2H) = 0.96,
  // dozens of standard errors low. The slab is thick and the gas dilute so that
  // pair counts are close to Poisson (their correlation through the wall
  // deficit adds under 20 % to the variance of the outer bins).
  std::mt19937_64 rng(2024);
  RadialDistribution rdf(3 * d, 15);
  for (int frame = 0; frame < 20; ++frame) rdf.accumulate(ideal_gas(20000, 40 * d, 40 * d, 0.37 * d, 41 * d, rng));
  ASSERT_EQ(rdf.frames(), 20u);
  const Deviation dev = deviation_from_one(rdf);
  std::printf("ideal gas, H = 40 d: mean g = %.5f, max |g - 1| = %.2f sigma, first bin %llu pairs\n",
              dev.mean_g, dev.max_sigma, static_cast<unsigned long long>(rdf.pair_counts()[0]));
  EXPECT_NEAR(dev.mean_g, 1.0, 0.01);
  EXPECT_LT(dev.max_sigma, 4.0);
}

TEST(RadialDistribution, IdealGasInAThinSlabIsOneUpToRMaxEqualH) {
  // r_max close to H, where only half of a shell stays in the slab: this is
  // where 1 - r/(2H) is tested hardest. Pair counts here are far from Poisson,
  // so the check is a plain tolerance on bins well above their noise.
  std::mt19937_64 rng(7);
  const double h = 4 * d;
  RadialDistribution rdf(3.9 * d, 13);
  for (int frame = 0; frame < 50; ++frame) rdf.accumulate(ideal_gas(2000, 20 * d, 20 * d, -2 * d, h + d, rng));
  const auto g = rdf.g(), r = rdf.r();
  double worst = 0;
  for (std::size_t b = 0; b < g.size(); ++b)
    if (r[b] > d) worst = std::max(worst, std::abs(g[b] - 1));
  std::printf("ideal gas, H = 4 d, r up to 3.9 d: max |g - 1| over r > d = %.4f, g(last) = %.4f\n", worst,
              g.back());
  EXPECT_LT(worst, 0.02);
}

// Pairs in each bin by visiting every pair, binned the way the class bins them.
std::vector<std::uint64_t> brute_force_pairs(const Frame& f, double r_max, std::size_t nbins) {
  std::vector<std::uint64_t> pairs(nbins, 0);
  const double dr = r_max / static_cast<double>(nbins);
  for (std::size_t i = 0; i < f.size(); ++i)
    for (std::size_t j = i + 1; j < f.size(); ++j) {
      double dx = f.x[j] - f.x[i], dy = f.y[j] - f.y[i];
      const double dz = f.z[j] - f.z[i];
      f.box.minimum_image(dx, dy);
      const double r2 = dx * dx + dy * dy + dz * dz;
      if (r2 >= r_max * r_max) continue;
      ++pairs[std::min(static_cast<std::size_t>(std::sqrt(r2) / dr), nbins - 1)];
    }
  return pairs;
}

TEST(RadialDistribution, PairCountsMatchBruteForce) {
  // lx = 2.5 r_max gives a row of only two cells, the cell grid's special case.
  std::mt19937_64 rng(99);
  const double r_max = 2 * d;
  for (double lx : {5 * d, 7.3 * d}) {
    const Frame f = ideal_gas(1500, lx, 14 * d, 0.1 * d, 6 * d, rng);
    RadialDistribution rdf(r_max, 40);
    rdf.compute(f);
    EXPECT_EQ(rdf.pair_counts(), brute_force_pairs(f, r_max, 40)) << "lx = " << lx / d << " d";
  }
}

TEST(RadialDistribution, SameResultWithOneAndTwoThreads) {
  std::mt19937_64 rng(5);
  const Frame f = ideal_gas(5000, 20 * d, 20 * d, 0, 12 * d, rng);
  RadialDistribution one(4 * d, 50), two(4 * d, 50);
  const int threads = omp_get_max_threads();
  omp_set_num_threads(1);
  one.compute(f);
  omp_set_num_threads(2);
  two.compute(f);
  omp_set_num_threads(threads);
  EXPECT_EQ(one.pair_counts(), two.pair_counts());
  EXPECT_EQ(one.g(), two.g());
}

// fcc slab with nearest-neighbour distance d: cubic cells of edge a = sqrt(2) d,
// (001) planes a/2 apart between the walls, the outer planes d/2 from them.
Frame fcc_slab(int nxy, int nz) {
  const double a = std::sqrt(2.0) * d, zlo = 0.2 * d;
  Frame f = empty_frame(nxy * a, nxy * a, zlo, (nz - 0.5) * a + d);
  lattice::for_each_fcc_site({0, 0, 0}, {nxy, nxy, nz}, [&](double i, double j, double k) {
    f.x.push_back((i + 0.25) * a);
    f.y.push_back((j + 0.25) * a);
    f.z.push_back(zlo + 0.5 * d + k * a);
  });
  return f;
}

TEST(RadialDistribution, FccFirstPeakAtTheDiameter) {
  const Frame f = fcc_slab(6, 4);  // 8 planes, H = 3.5 a = 4.95 d
  const std::size_t n = f.size();
  RadialDistribution rdf(2 * d, 101);  // d and sqrt(2) d fall inside bins, not on edges
  rdf.compute(f);
  const auto g = rdf.g(), r = rdf.r();

  for (std::size_t b = 0; b < g.size() && r[b] < 0.9 * d; ++b) EXPECT_EQ(g[b], 0.0) << "r = " << r[b] / d << " d";
  const auto first = static_cast<std::size_t>(std::find_if(g.begin(), g.end(), [](double v) { return v > 0; }) - g.begin());
  const auto highest = static_cast<std::size_t>(std::max_element(g.begin(), g.end()) - g.begin());
  EXPECT_NEAR(r[first], d, 0.5 * rdf.r_max() / 101);
  EXPECT_EQ(highest, first);

  // 12 neighbours at d, 4 of them missing for each particle of the two outer
  // planes (n/8 each); 6 at a = sqrt(2) d, 1 missing in the outer two planes on
  // each side. Pairs are counted once.
  EXPECT_EQ(rdf.pair_counts()[first], (12 * n - 2 * (n / 8) * 4) / 2);
  const auto second = static_cast<std::size_t>(std::sqrt(2.0) * d / (rdf.r_max() / 101));
  EXPECT_EQ(rdf.pair_counts()[second], (6 * n - 4 * (n / 8)) / 2);
  std::printf("fcc: first peak r = %.4f d, g = %.2f; g(sqrt 2 d) = %.2f\n", r[first] / d, g[first], g[second]);
}

TEST(RadialDistribution, RejectsRangesTheSlabCannotHold) {
  std::mt19937_64 rng(1);
  const Frame f = ideal_gas(100, 10 * d, 10 * d, 0, 4 * d, rng);  // H = 3 d
  EXPECT_THROW(RadialDistribution(3.5 * d, 10).compute(f), Error);  // beyond H
  const Frame wide = ideal_gas(100, 10 * d, 6 * d, 0, 10 * d, rng);
  EXPECT_THROW(RadialDistribution(3 * d, 10).compute(wide), Error);  // half of ly
  EXPECT_THROW(RadialDistribution(0, 10), Error);
  EXPECT_THROW(RadialDistribution(d, 0), Error);
}

}  // namespace
}  // namespace granvdw
