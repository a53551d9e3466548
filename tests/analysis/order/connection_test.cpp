#include "order/connection.hpp"

#include <gsl/gsl_sf_legendre.h>
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "analysis/lattices.hpp"
#include "granvdw/error.hpp"

namespace granvdw {
namespace {

constexpr double kD = 70e-6;

// In a perfect crystal every bond joins two identical q_6m (hcp's two layers
// differ by a rotation that leaves q_6m unchanged), so d_6 = 1 on every bond
// between bulk particles.
void expect_bulk_connected(const char* name, const Frame& f, double rc, int z) {
  SCOPED_TRACE(name);
  const NeighborList nl = neighbors(f, rc);
  Steinhardt order;
  order.compute(f, nl);
  ConnectionNumber c;
  c.compute(order, nl);
  std::size_t checked = 0;
  for (std::size_t i = 0; i < f.size(); ++i) {
    bool inner = true;
    for (std::uint32_t j : nl.of(i)) inner = inner && nl.count(j) == nl.count(i);
    if (nl.count(i) != static_cast<std::size_t>(z) || !inner) continue;
    EXPECT_EQ(c.xi()[i], z);
    EXPECT_EQ(c.solid()[i], z >= 6);
    ++checked;
  }
  EXPECT_GT(checked, 0u);
}

TEST(ConnectionNumber, PerfectCrystals) {
  expect_bulk_connected("fcc", lattice::fcc({4, 4, 4}, kD), 1.01 * kD, 12);
  expect_bulk_connected("hcp", lattice::hcp({5, 3, 4}, kD), 1.01 * kD, 12);
  expect_bulk_connected("bcc", lattice::bcc({5, 5, 5}, kD), 1.01 * kD, 8);
  expect_bulk_connected("sc", lattice::simple_cubic({6, 6, 6}, kD), 1.01 * kD, 6);
}

TEST(ConnectionNumber, ThresholdIsInclusive) {
  // Bulk simple cubic has xi = 6: solid at xi_min 6, not at 7.
  const Frame f = lattice::simple_cubic({6, 6, 6}, kD);
  const NeighborList nl = neighbors(f, 1.01 * kD);
  Steinhardt order;
  order.compute(f, nl);
  ConnectionNumber six, seven(0.8, 7);
  six.compute(order, nl);
  seven.compute(order, nl);
  for (std::size_t i = 0; i < f.size(); ++i)
    if (six.xi()[i] == 6) {
      EXPECT_EQ(six.solid()[i], 1);
      EXPECT_EQ(seven.solid()[i], 0);
    }
}

// d_6 through the addition theorem: sum_m q_6m(i) q_6m(j)* =
// 13/(4 pi) sum_{a in bonds(i), b in bonds(j)} P_6(a.b) / (N_i N_j); the
// 13/(4 pi) cancels in d_6.
TEST(ConnectionNumber, BruteForceOnDisorderedCrystal) {
  Frame f = lattice::fcc({4, 4, 4}, kD);
  std::mt19937_64 rng(17);
  std::normal_distribution<double> noise(0, 0.07 * kD);
  for (std::size_t i = 0; i < f.size(); ++i) {
    f.x[i] = Box::wrap(f.x[i] + noise(rng), f.box.lx);
    f.y[i] = Box::wrap(f.y[i] + noise(rng), f.box.ly);
    f.z[i] += noise(rng);
  }
  const NeighborList nl = neighbors(f, 1.2 * kD);
  Steinhardt order;
  order.compute(f, nl);

  std::vector<std::vector<std::array<double, 3>>> u(f.size());
  for (std::size_t i = 0; i < f.size(); ++i)
    for (std::uint32_t j : nl.of(i)) {
      double dx = f.x[j] - f.x[i], dy = f.y[j] - f.y[i], dz = f.z[j] - f.z[i];
      f.box.minimum_image(dx, dy);
      const double r = std::sqrt(dx * dx + dy * dy + dz * dz);
      u[i].push_back({dx / r, dy / r, dz / r});
    }
  const auto overlap = [&](std::size_t i, std::size_t j) {
    double s = 0;
    for (const auto& a : u[i])
      for (const auto& b : u[j])
        s += gsl_sf_legendre_Pl(6, std::clamp(a[0] * b[0] + a[1] * b[1] + a[2] * b[2], -1.0, 1.0));
    return s / (u[i].size() * u[j].size());
  };

  for (const auto& [dc, xi_min] : {std::pair{0.8, 6}, std::pair{0.9, 10}}) {
    ConnectionNumber c(dc, xi_min);
    c.compute(order, nl);
    std::size_t solid = 0;
    for (std::size_t i = 0; i < f.size(); ++i) {
      // Bonds within round-off of d_c may go either way.
      int sure = 0, maybe = 0;
      for (std::uint32_t j : nl.of(i)) {
        const double d6 = overlap(i, j) / std::sqrt(overlap(i, i) * overlap(j, j));
        sure += d6 > dc + 1e-9;
        maybe += d6 > dc - 1e-9;
      }
      EXPECT_GE(c.xi()[i], sure);
      EXPECT_LE(c.xi()[i], maybe);
      EXPECT_EQ(c.solid()[i], c.xi()[i] >= xi_min);
      solid += c.solid()[i];
    }
    std::printf("d_c %.1f, xi_min %d: %zu of %zu solid-like\n", dc, xi_min, solid, f.size());
    // The noise leaves a mix of solid-like and other particles.
    EXPECT_GT(solid, f.size() / 10);
    EXPECT_LT(solid, f.size());
  }
}

TEST(ConnectionNumber, IsolatedParticleHasNoConnections) {
  Frame f;
  f.box = {10 * kD, 10 * kD, 0, 10 * kD};
  f.x = {1 * kD, 5 * kD, 5.5 * kD};
  f.y = {1 * kD, 5 * kD, 5 * kD};
  f.z = {1 * kD, 5 * kD, 5 * kD};
  const NeighborList nl = neighbors(f, 1.01 * kD);
  Steinhardt order;
  order.compute(f, nl);
  ConnectionNumber c(0.8, 0);
  c.compute(order, nl);
  EXPECT_EQ(c.xi()[0], 0);
  // A lone pair shares one bond direction: d_6 = 1.
  EXPECT_EQ(c.xi()[1], 1);
  EXPECT_EQ(c.xi()[2], 1);
  // xi_min = 0 makes everything solid-like, the isolated particle included.
  EXPECT_EQ(c.solid()[0], 1);
}

TEST(ConnectionNumber, SameResultWithOneAndTwoThreads) {
  Frame f = lattice::fcc({5, 5, 4}, kD);
  std::mt19937_64 rng(23);
  std::normal_distribution<double> noise(0, 0.06 * kD);
  for (std::size_t i = 0; i < f.size(); ++i) f.z[i] += noise(rng);
  const NeighborList nl = neighbors(f, 1.2 * kD);
  Steinhardt order;
  order.compute(f, nl);
  ConnectionNumber one, two;
  const int threads = omp_get_max_threads();
  omp_set_num_threads(1);
  one.compute(order, nl);
  omp_set_num_threads(2);
  two.compute(order, nl);
  omp_set_num_threads(threads);
  EXPECT_TRUE(std::ranges::equal(one.xi(), two.xi()));
  EXPECT_TRUE(std::ranges::equal(one.solid(), two.solid()));
}

TEST(ConnectionNumber, RejectsBadInput) {
  EXPECT_THROW(ConnectionNumber(1.5), Error);
  EXPECT_THROW(ConnectionNumber(0.8, -1), Error);
  const Frame f = lattice::simple_cubic({3, 3, 3}, kD);
  const NeighborList nl = neighbors(f, 1.01 * kD);
  Steinhardt no_six(std::vector<int>{4});
  no_six.compute(f, nl);
  ConnectionNumber c;
  EXPECT_THROW(c.compute(no_six, nl), Error);
  Steinhardt order;
  order.compute(f, nl);
  EXPECT_THROW(c.compute(order, NeighborList{}), Error);
}

}  // namespace
}  // namespace granvdw
