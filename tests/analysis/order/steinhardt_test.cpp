#include "order/steinhardt.hpp"

#include <gsl/gsl_sf_coupling.h>
#include <gsl/gsl_sf_legendre.h>
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <cstdio>
#include <limits>
#include <numbers>
#include <random>
#include <vector>

#include "analysis/lattices.hpp"
#include "granvdw/error.hpp"

namespace granvdw {
namespace {

constexpr double kD = 70e-6;

std::vector<std::uint8_t> with_count(const NeighborList& nl, std::size_t z) {
  std::vector<std::uint8_t> mask(nl.size());
  for (std::size_t i = 0; i < nl.size(); ++i) mask[i] = nl.count(i) == z;
  return mask;
}

// Uniform, overlapping points in a slab of lx x ly x lz (in d).
Frame ideal_gas(std::size_t n, double lx, double ly, double lz, unsigned seed) {
  Frame f;
  f.diameter = kD;
  f.box = {lx * kD, ly * kD, 0, lz * kD};
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  for (std::size_t i = 0; i < n; ++i) {
    f.x.push_back(u(rng) * f.box.lx);
    f.y.push_back(u(rng) * f.box.ly);
    f.z.push_back(u(rng) * f.box.lz());
  }
  return f;
}

// A 108-particle fcc cluster with Gaussian noise, in the middle of a big box
// so that no bond crosses the periodic boundary.
Frame noisy_cluster(unsigned seed) {
  Frame f = lattice::fcc({3, 3, 3}, kD);
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> noise(0, 0.05 * kD);
  f.box = {20 * kD, 20 * kD, -10 * kD, 10 * kD};
  for (std::size_t i = 0; i < f.size(); ++i) {
    f.x[i] += 8 * kD + noise(rng);
    f.y[i] += 8 * kD + noise(rng);
    f.z[i] += -2 * kD + noise(rng);
  }
  return f;
}

// Unit bond vectors of i, minimum image in x and y.
std::vector<std::array<double, 3>> bonds(const Frame& f, const NeighborList& nl, std::size_t i) {
  std::vector<std::array<double, 3>> u;
  for (std::uint32_t j : nl.of(i)) {
    double dx = f.x[j] - f.x[i], dy = f.y[j] - f.y[i], dz = f.z[j] - f.z[i];
    f.box.minimum_image(dx, dy);
    const double r = std::sqrt(dx * dx + dy * dy + dz * dz);
    u.push_back({dx / r, dy / r, dz / r});
  }
  return u;
}

double dot(const std::array<double, 3>& a, const std::array<double, 3>& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

// ---------------------------------------------------------------------------
// Perfect lattices: bulk values against thesis table 2.2 (docs/model.md) and,
// where docs/model.md gives none, Steinhardt, Nelson & Ronchetti, PRB 28, 784
// (1983), table I.

struct Expected {
  double q4, q6, w4, w6;  // NaN: no reference value
};

void expect_lattice(const char* name, const Frame& f, double rc, std::size_t z,
                    const Expected& e) {
  SCOPED_TRACE(name);
  const NeighborList nl = neighbors(f, rc);
  const std::vector<std::uint8_t> bulk = with_count(nl, z);
  std::size_t nbulk = 0;
  for (auto b : bulk) nbulk += b;
  ASSERT_GT(nbulk, 0u);

  Steinhardt s;
  s.compute(f, nl);
  const BondOrder g4 = s.global(4, bulk), g6 = s.global(6, bulk);
  std::printf("%-14s Q4 %.4f  Q6 %.4f  W4 %+.4f  W6 %+.4f  (%zu bulk of %zu)\n", name, g4.q, g6.q,
              g4.w, g6.w, nbulk, f.size());
  const auto near = [](double got, double want) {
    if (!std::isnan(want)) {
      EXPECT_NEAR(got, want, 1e-3);
    }
  };
  near(g4.q, e.q4);
  near(g6.q, e.q6);
  near(g4.w, e.w4);
  near(g6.w, e.w6);

  // Every bulk particle of a perfect lattice sees the same shell, and so does
  // the average over a bulk particle and its (bulk) neighbours.
  for (std::size_t i = 0; i < f.size(); ++i) {
    if (!bulk[i]) continue;
    EXPECT_NEAR(s.ql(4)[i], g4.q, 1e-10);
    EXPECT_NEAR(s.ql(6)[i], g6.q, 1e-10);
    EXPECT_NEAR(s.wl(4)[i], g4.w, 1e-10);
    EXPECT_NEAR(s.wl(6)[i], g6.w, 1e-10);
    bool inner = true;
    for (std::uint32_t j : nl.of(i)) inner = inner && bulk[j];
    if (inner) {
      EXPECT_NEAR(s.qlbar(6)[i], g6.q, 1e-10);
    }
  }
}

constexpr double kNone = std::numeric_limits<double>::quiet_NaN();

TEST(Steinhardt, Fcc) {
  expect_lattice("fcc", lattice::fcc({4, 4, 4}, kD), 1.2 * kD, 12, {0.191, 0.575, -0.159, -0.013});
}

TEST(Steinhardt, Hcp) {
  expect_lattice("hcp", lattice::hcp({5, 3, 3}, kD), 1.2 * kD, 12, {0.097, 0.485, 0.134, -0.012});
}

TEST(Steinhardt, Bcc8) {
  expect_lattice("bcc (8 nb)", lattice::bcc({5, 5, 5}, kD), 1.07 * kD, 8,
                 {0.509, 0.629, kNone, kNone});
}

TEST(Steinhardt, Bcc14) {
  expect_lattice("bcc (14 nb)", lattice::bcc({5, 5, 5}, kD), 1.4 * kD, 14,
                 {0.036, 0.511, 0.159, 0.013});
}

TEST(Steinhardt, SimpleCubic) {
  expect_lattice("sc", lattice::simple_cubic({5, 5, 5}, kD), 1.2 * kD, 6,
                 {0.764, 0.354, 0.159, 0.013});
}

TEST(Steinhardt, IcosahedronCentre) {
  const Frame f = lattice::icosahedron(kD);
  const NeighborList nl = neighbors(f, 1.02 * kD);  // the vertices are 1.0515 d apart
  ASSERT_EQ(nl.count(0), 12u);
  Steinhardt s;
  s.compute(f, nl);
  std::printf("icosahedron    q4 %.4f  q6 %.4f  w6 %+.4f  (centre)\n", s.ql(4)[0], s.ql(6)[0],
              s.wl(6)[0]);
  EXPECT_NEAR(s.ql(4)[0], 0, 1e-12);
  EXPECT_NEAR(s.ql(6)[0], 0.663, 1e-3);
  EXPECT_NEAR(s.wl(6)[0], -0.170, 1e-3);
  // w_4 hat of a vanishing q_4 (here round-off) is defined as 0.
  EXPECT_EQ(s.wl(4)[0], 0);
  // Each vertex has one bond, whose q_l is 1 by the addition theorem; for
  // even l its q_lm is the centre's sum over 12 bonds divided by 12, so the
  // centre's average equals its own q_6.
  for (std::size_t i = 1; i < 13; ++i) EXPECT_NEAR(s.ql(6)[i], 1, 1e-12);
  EXPECT_NEAR(s.qlbar(6)[0], s.ql(6)[0], 1e-12);
  std::vector<std::uint8_t> centre(13, 0);
  centre[0] = 1;
  EXPECT_NEAR(s.global(6, centre).q, s.ql(6)[0], 1e-12);
  EXPECT_NEAR(s.global(6, centre).w, s.wl(6)[0], 1e-12);
}

// ---------------------------------------------------------------------------

// One bond across the periodic x boundary, against the explicit l = 2
// harmonics (Condon-Shortley phase): checks the minimum image, the phase
// convention and the negative-m symmetry of the per-particle q_lm.
TEST(Steinhardt, SingleBondHarmonics) {
  Frame f;
  f.box = {10 * kD, 10 * kD, -5 * kD, 5 * kD};
  f.x = {0.1 * kD, 9.7 * kD};
  f.y = {5.0 * kD, 5.3 * kD};
  f.z = {0.0, -0.2 * kD};
  const double dx = -0.4, dy = 0.3, dz = -0.2, r = std::sqrt(dx * dx + dy * dy + dz * dz);
  const double ct = dz / r, st = std::sqrt(1 - ct * ct), phi = std::atan2(dy, dx);
  const double pi = std::numbers::pi;
  const auto e = [&](int m) { return std::polar(1.0, m * phi); };
  const std::complex<double> y2[5] = {
      0.25 * std::sqrt(15 / (2 * pi)) * st * st * e(-2),
      0.5 * std::sqrt(15 / (2 * pi)) * st * ct * e(-1),
      0.25 * std::sqrt(5 / pi) * (3 * ct * ct - 1),
      -0.5 * std::sqrt(15 / (2 * pi)) * st * ct * e(1),
      0.25 * std::sqrt(15 / (2 * pi)) * st * st * e(2),
  };
  const NeighborList nl = neighbors(f, kD);
  ASSERT_EQ(nl.count(0), 1u);
  Steinhardt s({2, 3});
  s.compute(f, nl);
  for (int k = 0; k < 5; ++k) {
    // Y_2m(-u) = Y_2m(u): particle 1 sees the same harmonics.
    EXPECT_NEAR(std::abs(s.qlm(2, 0)[k] - y2[k]), 0, 1e-14) << "m = " << k - 2;
    EXPECT_NEAR(std::abs(s.qlm(2, 1)[k] - y2[k]), 0, 1e-14) << "m = " << k - 2;
  }
  // Odd l changes sign with the bond: Y_3m(-u) = -Y_3m(u).
  for (int k = 0; k < 7; ++k)
    EXPECT_NEAR(std::abs(s.qlm(3, 0)[k] + s.qlm(3, 1)[k]), 0, 1e-14);
  EXPECT_NEAR(s.ql(2)[0], 1, 1e-14);
  EXPECT_NEAR(s.ql(3)[1], 1, 1e-14);
  // Opposite bonds cancel for odd l.
  EXPECT_NEAR(s.Ql(3), 0, 1e-14);
  EXPECT_NEAR(s.Ql(2), 1, 1e-14);
}

// q_l and qbar_l through the addition theorem, sum_m Y_lm(a) Y_lm(b)* =
// (2l+1)/(4 pi) P_l(a.b): a computation that never touches Y_lm.
TEST(Steinhardt, AdditionTheoremBruteForce) {
  const Frame f = ideal_gas(600, 12, 12, 10, 7);
  const NeighborList nl = neighbors(f, 1.3 * kD);
  const std::vector<int> ls = {3, 4, 6, 8};
  Steinhardt s(ls);
  s.compute(f, nl);

  std::vector<std::vector<std::array<double, 3>>> u(f.size());
  std::size_t isolated = 0;
  for (std::size_t i = 0; i < f.size(); ++i) {
    u[i] = bonds(f, nl, i);
    isolated += u[i].empty();
  }
  ASSERT_GT(isolated, 0u);  // the N_b = 0 convention is exercised
  // sum_{a in A, b in B} P_l(a.b) / (|A| |B|), zero if either set is empty
  const auto pair_sum = [&](int l, std::size_t i, std::size_t j) {
    if (u[i].empty() || u[j].empty()) return 0.0;
    double s = 0;
    for (const auto& a : u[i])
      for (const auto& b : u[j]) s += gsl_sf_legendre_Pl(l, std::clamp(dot(a, b), -1.0, 1.0));
    return s / (u[i].size() * u[j].size());
  };
  for (int l : ls)
    for (std::size_t i = 0; i < f.size(); ++i) {
      EXPECT_NEAR(s.ql(l)[i], std::sqrt(std::max(0.0, pair_sum(l, i, i))), 1e-12);
      std::vector<std::size_t> group = {i};
      for (std::uint32_t j : nl.of(i)) group.push_back(j);
      double sb = 0;
      for (std::size_t a : group)
        for (std::size_t b : group) sb += pair_sum(l, a, b);
      sb /= group.size() * group.size();
      EXPECT_NEAR(s.qlbar(l)[i], std::sqrt(std::max(0.0, sb)), 1e-12);
      if (u[i].empty()) {
        EXPECT_EQ(s.ql(l)[i], 0);
        EXPECT_EQ(s.wl(l)[i], 0);
        EXPECT_EQ(s.qlbar(l)[i], 0);
      }
    }
}

// w_l hat as the plain sum over all (m1, m2, m3), from the q_lm getter.
TEST(Steinhardt, ThirdOrderInvariantBruteForce) {
  const Frame f = noisy_cluster(19);
  const NeighborList nl = neighbors(f, 1.2 * kD);
  const std::vector<int> ls = {3, 4, 6, 8};
  Steinhardt s(ls);
  s.compute(f, nl);
  for (int l : ls)
    for (std::size_t i = 0; i < f.size(); ++i) {
      const auto q = s.qlm(l, i);
      double norm = 0;
      for (const auto& v : q) norm += std::norm(v);
      std::complex<double> w = 0;
      for (int m1 = -l; m1 <= l; ++m1)
        for (int m2 = -l; m2 <= l; ++m2) {
          const int m3 = -m1 - m2;
          if (std::abs(m3) > l) continue;
          w += gsl_sf_coupling_3j(2 * l, 2 * l, 2 * l, 2 * m1, 2 * m2, 2 * m3) * q[m1 + l] *
               q[m2 + l] * q[m3 + l];
        }
      w /= norm * std::sqrt(norm);
      EXPECT_NEAR(w.imag(), 0, 1e-12);
      EXPECT_NEAR(s.wl(l)[i], w.real(), 1e-12) << "l = " << l << ", particle " << i;
    }
}

TEST(Steinhardt, RotationInvariance) {
  const Frame f = noisy_cluster(11);
  // A random rotation (uniform quaternion) about the cluster's centroid.
  std::mt19937_64 rng(5);
  std::normal_distribution<double> g(0, 1);
  double w = g(rng), a = g(rng), b = g(rng), c = g(rng);
  const double nq = std::sqrt(w * w + a * a + b * b + c * c);
  w /= nq, a /= nq, b /= nq, c /= nq;
  const double rot[3][3] = {
      {1 - 2 * (b * b + c * c), 2 * (a * b - c * w), 2 * (a * c + b * w)},
      {2 * (a * b + c * w), 1 - 2 * (a * a + c * c), 2 * (b * c - a * w)},
      {2 * (a * c - b * w), 2 * (b * c + a * w), 1 - 2 * (a * a + b * b)}};
  double cx = 0, cy = 0, cz = 0;
  for (std::size_t i = 0; i < f.size(); ++i) cx += f.x[i], cy += f.y[i], cz += f.z[i];
  cx /= f.size(), cy /= f.size(), cz /= f.size();
  Frame r = f;
  for (std::size_t i = 0; i < f.size(); ++i) {
    const double p[3] = {f.x[i] - cx, f.y[i] - cy, f.z[i] - cz};
    r.x[i] = cx + rot[0][0] * p[0] + rot[0][1] * p[1] + rot[0][2] * p[2];
    r.y[i] = cy + rot[1][0] * p[0] + rot[1][1] * p[1] + rot[1][2] * p[2];
    r.z[i] = cz + rot[2][0] * p[0] + rot[2][1] * p[1] + rot[2][2] * p[2];
  }
  const NeighborList nf = neighbors(f, 1.2 * kD), nr = neighbors(r, 1.2 * kD);
  ASSERT_EQ(nf.index, nr.index);
  ASSERT_EQ(nf.offset, nr.offset);

  const std::vector<int> ls = {2, 3, 4, 5, 6, 8};
  Steinhardt sf(ls), sr(ls);
  sf.compute(f, nf);
  sr.compute(r, nr);
  for (int l : ls) {
    SCOPED_TRACE(l);
    for (std::size_t i = 0; i < f.size(); ++i) {
      EXPECT_NEAR(sf.ql(l)[i], sr.ql(l)[i], 1e-10);
      EXPECT_NEAR(sf.wl(l)[i], sr.wl(l)[i], 1e-10);
      EXPECT_NEAR(sf.qlbar(l)[i], sr.qlbar(l)[i], 1e-10);
    }
    EXPECT_NEAR(sf.Ql(l), sr.Ql(l), 1e-10);
    EXPECT_NEAR(sf.Wl(l), sr.Wl(l), 1e-10);
  }
  // The rotation changes the q_lm themselves: the test is not vacuous.
  EXPECT_GT(std::abs(sf.qlm(6, 50)[9] - sr.qlm(6, 50)[9]), 1e-3);
}

// Q_l of M independent isotropic bond directions is about 1/sqrt(M); each
// pair enters twice with the same even-l harmonics, so M = bonds / 2.
TEST(Steinhardt, IdealGasGlobalOrderIsSmall) {
  const Frame f = ideal_gas(8000, 20, 20, 20, 3);
  const NeighborList nl = neighbors(f, 1.01 * kD);
  Steinhardt s;
  s.compute(f, nl);
  const double bonds = static_cast<double>(nl.index.size());
  ASSERT_GT(bonds, 20000);
  const double noise = std::sqrt(2 / bonds);
  std::printf("ideal gas      Q4 %.4f  Q6 %.4f  (1/sqrt(M) = %.4f)\n", s.Ql(4), s.Ql(6), noise);
  EXPECT_LT(s.Ql(6), 4 * noise);
  EXPECT_LT(s.Ql(4), 4 * noise);
  EXPECT_GT(s.Ql(6), 0.1 * noise);
  // The local values are large: a few bonds are never isotropic.
  double mean = 0;
  for (double q : s.ql(6)) mean += q;
  EXPECT_GT(mean / f.size(), 0.3);
}

TEST(Steinhardt, MaskSelectsBonds) {
  // A perfect fcc block plus a dense ideal gas: the global Q_6 is the
  // crystal's over the crystal's bulk, and lower over everything.
  Frame f = lattice::fcc({4, 4, 3}, kD);
  const std::size_t ncrystal = f.size();
  const Frame gas = ideal_gas(600, 4 * std::sqrt(2.0), 4 * std::sqrt(2.0), 6, 9);
  for (std::size_t i = 0; i < gas.size(); ++i) {
    f.x.push_back(gas.x[i]);
    f.y.push_back(gas.y[i]);
    f.z.push_back(f.box.zhi + 1.5 * kD + gas.z[i]);
  }
  f.box.zhi += 8 * kD;
  const NeighborList nl = neighbors(f, 1.01 * kD);
  std::vector<std::uint8_t> bulk = with_count(nl, 12);
  for (std::size_t i = ncrystal; i < f.size(); ++i) bulk[i] = 0;
  Steinhardt s;
  s.compute(f, nl);
  EXPECT_NEAR(s.global(6, bulk).q, 0.575, 1e-3);
  EXPECT_LT(s.Ql(6), 0.5);
  EXPECT_EQ(s.global(6, std::vector<std::uint8_t>(f.size(), 0)).q, 0);
  EXPECT_EQ(s.global(6, std::vector<std::uint8_t>(f.size(), 1)).q, s.Ql(6));
}

TEST(Steinhardt, SameResultWithOneAndTwoThreads) {
  const Frame f = ideal_gas(3000, 12, 12, 12, 13);
  const NeighborList nl = neighbors(f, 1.3 * kD);
  Steinhardt one, two;
  const int threads = omp_get_max_threads();
  omp_set_num_threads(1);
  one.compute(f, nl);
  omp_set_num_threads(2);
  two.compute(f, nl);
  omp_set_num_threads(threads);
  for (int l : {4, 6}) {
    EXPECT_TRUE(std::ranges::equal(one.qlm(l), two.qlm(l)));
    EXPECT_TRUE(std::ranges::equal(one.ql(l), two.ql(l)));
    EXPECT_TRUE(std::ranges::equal(one.wl(l), two.wl(l)));
    EXPECT_TRUE(std::ranges::equal(one.qlbar(l), two.qlbar(l)));
    EXPECT_EQ(one.Ql(l), two.Ql(l));
    EXPECT_EQ(one.Wl(l), two.Wl(l));
  }
}

TEST(Steinhardt, RejectsBadInput) {
  EXPECT_THROW(Steinhardt(std::vector<int>{}), Error);
  EXPECT_THROW(Steinhardt(std::vector<int>{-1}), Error);
  EXPECT_THROW(Steinhardt(std::vector<int>{6, 4, 6}), Error);
  const Frame f = lattice::simple_cubic({3, 3, 3}, kD);
  NeighborList nl = neighbors(f, 1.2 * kD);
  Steinhardt s;
  s.compute(f, nl);
  EXPECT_THROW(s.ql(8), Error);
  EXPECT_THROW(s.global(6, std::vector<std::uint8_t>(3, 1)), Error);
  NeighborList short_list;
  EXPECT_THROW(s.compute(f, short_list), Error);
  Frame twin = f;
  twin.x.push_back(f.x[0]);
  twin.y.push_back(f.y[0]);
  twin.z.push_back(f.z[0]);
  EXPECT_THROW(s.compute(twin, neighbors(twin, 1.2 * kD)), Error);
}

}  // namespace
}  // namespace granvdw
