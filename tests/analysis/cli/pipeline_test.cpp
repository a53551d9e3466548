#include "pipeline.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include "analysis/lattices.hpp"
#include "granvdw/error.hpp"

namespace granvdw {
namespace {

constexpr double kD = 70e-6;

bool in_bulk(const Frame& f, std::size_t i) {
  const auto [lo, hi] = std::minmax_element(f.z.begin(), f.z.end());
  return f.z[i] > *lo + kD && f.z[i] < *hi - kD;
}

// Thesis table 2.2 / docs/model.md section 5; phi_loc = pi / (3 sqrt 2).
TEST(FrameAnalysis, FccBulkHasTheReferenceValues) {
  const Frame f = lattice::fcc({4, 4, 4}, kD);
  FrameAnalysis a;
  a.compute(f);
  ASSERT_EQ(a.size(), f.size());
  EXPECT_DOUBLE_EQ(a.cutoff(), 1.01 * kD);
  std::size_t bulk = 0;
  for (std::size_t i = 0; i < f.size(); ++i) {
    if (!in_bulk(f, i)) continue;
    ++bulk;
    EXPECT_EQ(a.coordination()[i], 12);
    EXPECT_NEAR(a.order().ql(4)[i], 0.19094, 1e-4);
    EXPECT_NEAR(a.order().ql(6)[i], 0.57452, 1e-4);
    EXPECT_NEAR(a.order().wl(4)[i], -0.15932, 1e-4);
    EXPECT_NEAR(a.order().wl(6)[i], -0.01316, 1e-4);
    EXPECT_NEAR(a.order().qlbar(6)[i], 0.57452, 1e-4);  // every neighbour alike: qbar = q
    EXPECT_EQ(a.connection().xi()[i], 12);
    EXPECT_EQ(a.clusters().ids()[i], 0);
    EXPECT_NEAR(a.voronoi().phi_loc()[i], std::numbers::pi / (3 * std::sqrt(2.0)), 1e-9);
    EXPECT_NEAR(a.voronoi().volume()[i], kD * kD * kD / std::sqrt(2.0), 1e-9 * kD * kD * kD);
  }
  EXPECT_EQ(bulk, 4u * 4 * 4 * 4 / 2);  // the 4 middle of the 8 (001) layers
  // The whole block is one solid cluster; the cells fill the slab.
  EXPECT_EQ(a.clusters().count(), 1u);
  EXPECT_NEAR(a.voronoi().total_volume() / f.box.volume(), 1.0, 1e-12);
}

TEST(FrameAnalysis, AnIsolatedParticleIsGas) {
  Frame f = lattice::fcc({4, 4, 2}, kD);
  f.box.zhi += 6 * kD;
  f.x.push_back(0.3 * f.box.lx);
  f.y.push_back(0.6 * f.box.ly);
  f.z.push_back(f.box.zhi - 2 * kD);
  FrameAnalysis a;
  a.compute(f);
  const std::size_t gas = f.size() - 1;
  EXPECT_EQ(a.coordination()[gas], 0);
  EXPECT_EQ(a.order().ql(6)[gas], 0.0);
  EXPECT_EQ(a.connection().xi()[gas], 0);
  EXPECT_EQ(a.connection().solid()[gas], 0);
  EXPECT_EQ(a.clusters().ids()[gas], -1);
  EXPECT_LT(a.voronoi().phi_loc()[gas], 0.1);
}

// The settings reach the parts: r_c below the fcc spacing leaves no bonds,
// a threshold above 1 makes nothing connected, xi_min 13 nothing solid.
TEST(FrameAnalysis, SettingsReachTheParts) {
  const Frame f = lattice::fcc({3, 3, 3}, kD);
  FrameAnalysis tight({.rc = 0.99});
  tight.compute(f);
  EXPECT_EQ(*std::max_element(tight.coordination().begin(), tight.coordination().end()), 0);
  FrameAnalysis strict({.rc = 1.01, .d_c = 0.8, .xi_min = 13});
  strict.compute(f);
  EXPECT_EQ(strict.clusters().count(), 0u);
  EXPECT_EQ(*std::max_element(strict.connection().xi().begin(), strict.connection().xi().end()), 12);
  EXPECT_THROW(FrameAnalysis({.rc = 0}), Error);
}

// A dilute frame leaves a wide ghost margin for the next one: same volumes.
TEST(FrameAnalysis, ResultsDoNotDependOnThePreviousFrame) {
  Frame gas;
  gas.diameter = kD;
  gas.box = {12 * kD, 10 * kD, 0, 10 * kD};
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0.05, 0.95);
  for (int i = 0; i < 150; ++i) {
    gas.x.push_back(u(rng) * gas.box.lx);
    gas.y.push_back(u(rng) * gas.box.ly);
    gas.z.push_back(u(rng) * gas.box.zhi);
  }
  Frame dense = lattice::fcc({3, 3, 3}, kD);
  for (std::size_t i = 0; i < dense.size(); ++i) dense.z[i] += 0.01 * kD * std::sin(1.0 * i);

  FrameAnalysis fresh, used;
  fresh.compute(dense);
  used.compute(gas);
  used.compute(dense);
  EXPECT_EQ(used.voronoi().margin(), fresh.voronoi().margin());
  for (std::size_t i = 0; i < dense.size(); ++i) {
    EXPECT_EQ(used.voronoi().volume()[i], fresh.voronoi().volume()[i]);
    EXPECT_EQ(used.order().ql(6)[i], fresh.order().ql(6)[i]);
  }
}

TEST(FrameAnalysis, NeedsADiameter) {
  Frame f = lattice::fcc({3, 3, 3}, kD);
  f.diameter = 0;
  FrameAnalysis a;
  EXPECT_THROW(a.compute(f), Error);
}

}  // namespace
}  // namespace granvdw
