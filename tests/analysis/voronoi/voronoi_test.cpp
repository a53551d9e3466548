#include "voronoi/voronoi.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "analysis/lattices.hpp"
#include "brute_force_cell.hpp"
#include "granvdw/error.hpp"

namespace granvdw {
namespace {

constexpr double kD = 70e-6;  // the thesis diameter: SI scales in every test

// Hard spheres at filling fraction phi: a cubic lattice melted by Monte Carlo
// moves that reject overlaps with each other and with the walls.
Frame random_packing(double phi, std::size_t n, double lx, double ly, double zlo, ZBoundary zb,
                     unsigned seed) {
  Frame f;
  f.diameter = kD;
  f.step = 7;
  const double lz = n * std::numbers::pi / 6 * std::pow(kD, 3) / (phi * lx * ly);
  f.box = {lx, ly, zlo, zlo + lz};
  const bool walls = zb == ZBoundary::walls;
  const double z0 = walls ? zlo + kD / 2 : zlo, z1 = walls ? zlo + lz - kD / 2 : zlo + lz;

  // Lattice sites a little over d apart, n of them drawn at random.
  const double s = 1.001 * kD;
  const int nx = static_cast<int>(lx / s), ny = static_cast<int>(ly / s);
  const int nz = static_cast<int>((z1 - z0) / s) + (walls ? 1 : 0);
  std::vector<int> sites(nx * ny * nz);
  for (std::size_t k = 0; k < sites.size(); ++k) sites[k] = static_cast<int>(k);
  std::mt19937_64 rng(seed);
  std::shuffle(sites.begin(), sites.end(), rng);
  for (std::size_t i = 0; i < n; ++i) {
    const int k = sites.at(i);
    f.x.push_back((k % nx + 0.5) * lx / nx);
    f.y.push_back((k / nx % ny + 0.5) * ly / ny);
    const int layer = k / (nx * ny);
    f.z.push_back(z0 + layer * s);
  }
  const auto overlaps = [&](std::size_t i, double x, double y, double z) {
    if (walls && (z < z0 || z > z1)) return true;
    for (std::size_t j = 0; j < n; ++j) {
      if (j == i) continue;
      double dx = x - f.x[j], dy = y - f.y[j], dz = z - f.z[j];
      f.box.minimum_image(dx, dy);
      if (!walls) dz -= lz * std::round(dz / lz);
      if (dx * dx + dy * dy + dz * dz < kD * kD) return true;
    }
    return false;
  };
  std::uniform_real_distribution<double> step(-0.3 * kD, 0.3 * kD);
  for (int sweep = 0; sweep < 60; ++sweep)
    for (std::size_t i = 0; i < n; ++i) {
      const double x = Box::wrap(f.x[i] + step(rng), lx), y = Box::wrap(f.y[i] + step(rng), ly);
      double z = f.z[i] + step(rng);
      if (!walls) z = zlo + Box::wrap(z - zlo, lz);
      if (!overlaps(i, x, y, z)) f.x[i] = x, f.y[i] = y, f.z[i] = z;
    }
  return f;
}

double sum(const std::vector<double>& v) {
  double s = 0;
  for (double u : v) s += u;
  return s;
}

struct Case {
  double phi;
  std::size_t n;
  ZBoundary zb;
};

class RandomPacking : public ::testing::TestWithParam<Case> {
 protected:
  Frame frame() const {
    const Case c = GetParam();
    // zlo off zero catches mirror images taken about z = 0 instead of the wall.
    return random_packing(c.phi, c.n, 7 * kD, 6 * kD, 0.3 * kD, c.zb, 11);
  }
};

TEST_P(RandomPacking, VolumesFillTheBox) {
  const Frame f = frame();
  VoronoiVolumes v(GetParam().zb);
  v.compute(f);
  ASSERT_EQ(v.volume().size(), f.size());
  EXPECT_NEAR(v.total_volume() / f.box.volume(), 1, 1e-9);
  EXPECT_DOUBLE_EQ(v.total_volume(), sum(v.volume()));
  for (std::size_t i = 0; i < f.size(); ++i) {
    const double sphere = std::numbers::pi / 6 * std::pow(kD, 3);
    EXPECT_GT(v.volume()[i], sphere);  // non-overlapping spheres fit their cells
    EXPECT_DOUBLE_EQ(v.phi_loc()[i], sphere / v.volume()[i]);
  }
}

TEST_P(RandomPacking, CellsMatchBruteForce) {
  const Frame f = frame();
  const ZBoundary zb = GetParam().zb;
  VoronoiVolumes v(zb);
  v.compute(f);
  const auto extreme = [&](const std::vector<double>& u, bool lowest) {
    const auto it =
        lowest ? std::min_element(u.begin(), u.end()) : std::max_element(u.begin(), u.end());
    return static_cast<std::size_t>(it - u.begin());
  };
  // Next to each wall (or the periodic z boundary), next to the periodic x
  // and y boundaries, and two in the bulk.
  const std::vector<std::size_t> picks{extreme(f.z, true),  extreme(f.z, false), extreme(f.x, true),
                                       extreme(f.x, false), extreme(f.y, true),  0, f.size() / 2};
  for (std::size_t i : picks) {
    const double reference = test::brute_force_cell_volume(f, i, zb);
    EXPECT_NEAR(v.volume()[i] / reference, 1, 1e-9) << "particle " << i;
  }
}

INSTANTIATE_TEST_SUITE_P(Voronoi, RandomPacking,
                         ::testing::Values(Case{0.05, 60, ZBoundary::walls},
                                           Case{0.3, 300, ZBoundary::walls},
                                           Case{0.05, 60, ZBoundary::periodic},
                                           Case{0.3, 300, ZBoundary::periodic}),
                         [](const auto& info) {
                           const bool walls = info.param.zb == ZBoundary::walls;
                           return std::string(walls ? "Walls" : "Periodic") + "Phi" +
                                  std::to_string(static_cast<int>(100 * info.param.phi));
                         });

// Touching spheres on an fcc lattice, nx x ny x nz conventional cells, the
// lattice starting at height z0.
Frame fcc(int nx, int ny, int nz, double z0) {
  const double a = std::numbers::sqrt2 * kD;
  Frame f;
  f.diameter = kD;
  f.box = {nx * a, ny * a, 0, 0};
  lattice::for_each_fcc_site({0, 0, 0}, {nx, ny, nz}, [&](double i, double j, double k) {
    f.x.push_back((i + 0.25) * a);
    f.y.push_back((j + 0.25) * a);
    f.z.push_back(z0 + (k + 0.25) * a);
  });
  return f;
}

const double kFcc = std::numbers::pi / (3 * std::numbers::sqrt2);

TEST(VoronoiFcc, BulkOfAFullyPeriodicCrystal) {
  const double a = std::numbers::sqrt2 * kD;
  Frame f = fcc(4, 3, 5, 0.3 * kD);
  f.box.zlo = 0.3 * kD;
  f.box.zhi = 0.3 * kD + 5 * a;
  VoronoiVolumes v(ZBoundary::periodic);
  v.compute(f);
  for (std::size_t i = 0; i < f.size(); ++i) EXPECT_NEAR(v.phi_loc()[i], kFcc, 1e-6) << i;
  EXPECT_NEAR(v.total_volume() / f.box.volume(), 1, 1e-9);
}

TEST(VoronoiFcc, BulkOfACrystalBetweenDistantWalls) {
  const double a = std::numbers::sqrt2 * kD;
  const double zlo = 0.3 * kD, gap = 2 * kD;
  Frame f = fcc(4, 4, 6, zlo + gap);
  f.box.zlo = zlo;
  f.box.zhi = zlo + gap + 6 * a + gap;
  VoronoiVolumes v;
  v.compute(f);
  std::size_t bulk = 0;
  for (std::size_t i = 0; i < f.size(); ++i) {
    // Two conventional cells away from the free lattice faces.
    if (f.z[i] < zlo + gap + 2 * a || f.z[i] > f.box.zhi - gap - 2 * a) continue;
    EXPECT_NEAR(v.phi_loc()[i], kFcc, 1e-6) << i;
    ++bulk;
  }
  EXPECT_GT(bulk, 100u);
  EXPECT_NEAR(v.total_volume() / f.box.volume(), 1, 1e-9);
}

// A simple cubic crystal shaken by 1e-13 d: its square faces become slivers
// whose circumcentres double arithmetic misplaces by up to 1e-2 d.
TEST(VoronoiSlivers, NearlyDegenerateLatticeKeepsItsVolumes) {
  const double a = kD, zlo = 0.3 * kD;
  const int nx = 6, ny = 5, nz = 7;
  Frame f;
  f.diameter = kD;
  f.box = {nx * a, ny * a, zlo, zlo + nz * a};
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> noise(-1e-13 * kD, 1e-13 * kD);
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < ny; ++j)
      for (int k = 0; k < nz; ++k) {
        f.x.push_back((i + 0.25) * a + noise(rng));
        f.y.push_back((j + 0.25) * a + noise(rng));
        f.z.push_back(zlo + (k + 0.25) * a + noise(rng));
      }
  VoronoiVolumes v(ZBoundary::periodic);
  v.compute(f);
  for (std::size_t i = 0; i < f.size(); ++i)
    EXPECT_NEAR(v.phi_loc()[i], std::numbers::pi / 6, 1e-9) << i;
}

TEST(VoronoiMargin, DiluteGasWidensATooSmallMargin) {
  const Frame f = random_packing(0.05, 400, 14 * kD, 12 * kD, 0.3 * kD, ZBoundary::walls, 5);
  VoronoiVolumes large;
  large.set_start_margin(f.box.ly);  // wider than any cell needs
  large.compute(f);
  // Every start below what the gas needs (several d), each widened along its
  // own sequence of passes.
  for (double start = 0.1; start < 4; start += 0.3) {
    VoronoiVolumes small;
    small.set_start_margin(start * kD);
    small.compute(f);
    EXPECT_GT(small.margin(), start * kD);
    EXPECT_LT(small.margin(), large.margin());
    ASSERT_EQ(small.volume().size(), large.volume().size());
    for (std::size_t i = 0; i < f.size(); ++i)
      ASSERT_NEAR(small.volume()[i] / large.volume()[i], 1, 1e-12)
          << "start " << start << " d, particle " << i;
  }
}

// One particle in a long thin box: its cell is the whole box, closed by
// images and circumspheres that reach many box widths beyond ly.
TEST(VoronoiMargin, LoneParticleFillsTheBox) {
  for (const ZBoundary zb : {ZBoundary::walls, ZBoundary::periodic}) {
    Frame f;
    f.diameter = kD;
    f.box = {50 * kD, 2 * kD, 0.3 * kD, 2.3 * kD};
    f.x = {20 * kD};
    f.y = {kD};
    f.z = {1.1 * kD};
    VoronoiVolumes v(zb);
    v.compute(f);
    ASSERT_EQ(v.volume().size(), 1u);
    EXPECT_NEAR(v.volume()[0] / f.box.volume(), 1, 1e-9);
    EXPECT_GT(v.margin(), 2 * f.box.ly);
  }
}

// A jittered fcc ball without any gas in the reduced box of the validation
// runs (40 d x 10 d x 18.5 d): the cells of its surface fill the empty box,
// reaching several box widths in y, and shallow ghost layers would cut them.
Frame aggregate_without_gas() {
  Frame f;
  f.diameter = kD;
  f.step = 31;
  f.box = {40 * kD, 10 * kD, 0.3 * kD, 18.8 * kD};
  std::mt19937_64 rng(41);
  std::uniform_real_distribution<double> u(-0.01 * kD, 0.01 * kD);
  const double a = 1.02 * std::numbers::sqrt2 * kD, radius = 4 * kD;
  const test::Vec3 centre{31 * kD, 6 * kD, 5 * kD};  // wrapping across x = lx
  lattice::for_each_fcc_site({-4, -4, -4}, {9, 9, 9}, [&](double i, double j, double k) {
    const test::Vec3 r{i * a, j * a, k * a};
    if (test::dot(r, r) > radius * radius) return;
    f.x.push_back(Box::wrap(centre[0] + r[0] + u(rng), f.box.lx));
    f.y.push_back(Box::wrap(centre[1] + r[1] + u(rng), f.box.ly));
    f.z.push_back(centre[2] + r[2] + u(rng));
  });
  return f;
}

TEST(VoronoiMargin, AggregateWithoutGasInANarrowBox) {
  const Frame f = aggregate_without_gas();
  VoronoiVolumes one, many;
  one.set_slabs(1);
  many.set_slabs(8);
  one.compute(f);
  many.compute(f);
  EXPECT_GT(many.margin(), f.box.ly);  // ghosts beyond one box edge were needed
  EXPECT_NEAR(many.total_volume() / f.box.volume(), 1, 1e-9);
  ASSERT_EQ(one.volume().size(), f.size());
  for (std::size_t i = 0; i < f.size(); ++i) ASSERT_EQ(many.volume()[i], one.volume()[i]) << i;

  // The largest cells, the outermost particles in y and z, and the central one.
  std::vector<std::size_t> order(f.size());
  for (std::size_t i = 0; i < f.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(),
            [&](std::size_t p, std::size_t q) { return many.volume()[p] > many.volume()[q]; });
  std::vector<std::size_t> picks(order.begin(), order.begin() + 4);
  const auto off_centre = [&](std::size_t i) {
    double dx = f.x[i] - 31 * kD, dy = f.y[i] - 6 * kD;
    f.box.minimum_image(dx, dy);
    return dx * dx + dy * dy + (f.z[i] - 5 * kD) * (f.z[i] - 5 * kD);
  };
  std::size_t inner = 0;
  for (std::size_t i = 1; i < f.size(); ++i)
    if (off_centre(i) < off_centre(inner)) inner = i;
  picks.push_back(inner);
  for (const auto* u : {&f.y, &f.z}) {
    picks.push_back(static_cast<std::size_t>(std::min_element(u->begin(), u->end()) - u->begin()));
    picks.push_back(static_cast<std::size_t>(std::max_element(u->begin(), u->end()) - u->begin()));
  }
  for (std::size_t i : picks) {
    const double reference = test::brute_force_cell_volume(f, i, ZBoundary::walls);
    EXPECT_NEAR(many.volume()[i] / reference, 1, 1e-9) << "particle " << i;
  }
  // A surface cell spans much of the empty box; the central one is the fcc cell.
  EXPECT_GT(many.volume()[order.front()], 100 * std::pow(kD, 3));
  EXPECT_NEAR(many.phi_loc()[inner] / (kFcc / std::pow(1.02, 3)), 1, 0.01);  // jitter
}

TEST(VoronoiInput, ParticleOutsideTheWallsIsAnError) {
  Frame f = random_packing(0.05, 60, 7 * kD, 6 * kD, 0.3 * kD, ZBoundary::walls, 3);
  f.z[5] = f.box.zlo - 0.1 * kD;
  VoronoiVolumes v;
  EXPECT_THROW(v.compute(f), Error);
}

TEST(VoronoiThreads, OneAndTwoThreadsAgreeExactly) {
  const Frame f = random_packing(0.3, 300, 7 * kD, 6 * kD, 0.3 * kD, ZBoundary::walls, 17);
  const int threads = omp_get_max_threads();
  VoronoiVolumes one, two;
  omp_set_num_threads(1);
  one.compute(f);
  omp_set_num_threads(2);
  two.compute(f);
  omp_set_num_threads(threads);
  EXPECT_EQ(one.volume(), two.volume());
  EXPECT_EQ(one.margin(), two.margin());
}

// A crystalline plug across the box (fcc, jittered so that no five sites are
// cospherical) in a dilute gas: cells of very different sizes side by side,
// those of the gas reaching across several narrow slabs.
Frame plug_in_gas() {
  Frame f;
  f.diameter = kD;
  f.step = 9;
  f.box = {40 * kD, 10 * kD, 0.3 * kD, 9.3 * kD};
  std::mt19937_64 rng(23);
  std::uniform_real_distribution<double> u(0, 1);
  const double a = 1.01 * std::numbers::sqrt2 * kD, x0 = 14 * kD;
  lattice::for_each_fcc_site({0, 0, 0}, {7, 7, 6}, [&](double i, double j, double k) {
    const double z = f.box.zlo + 0.55 * kD + k * a;
    if (z > f.box.zhi - 0.55 * kD) return;
    f.x.push_back(x0 + i * a + 0.02 * kD * (u(rng) - 0.5));
    f.y.push_back(j * a + 0.02 * kD * (u(rng) - 0.5));
    f.z.push_back(z + 0.02 * kD * (u(rng) - 0.5));
  });
  const std::size_t plug = f.size();
  while (f.size() < plug + 250) {
    const double x = Box::wrap(x0 + 7 * a + kD + u(rng) * (f.box.lx - 7 * a - 2 * kD), f.box.lx);
    const double y = u(rng) * f.box.ly;
    const double z = f.box.zlo + 0.5 * kD + u(rng) * (f.box.lz() - kD);
    bool free = true;
    for (std::size_t j = 0; j < f.size() && free; ++j) {
      double dx = x - f.x[j], dy = y - f.y[j];
      f.box.minimum_image(dx, dy);
      free = dx * dx + dy * dy + (z - f.z[j]) * (z - f.z[j]) >= kD * kD;
    }
    if (free) f.x.push_back(x), f.y.push_back(y), f.z.push_back(z);
  }
  return f;
}

TEST(VoronoiSlabs, CellsDoNotDependOnTheSlabs) {
  const Frame f = plug_in_gas();
  constexpr std::size_t kSlabs = 9;  // 4.4 d wide, narrower than the gas cells
  VoronoiVolumes one, many, chosen;
  one.set_slabs(1);
  many.set_slabs(kSlabs);
  one.compute(f);
  many.compute(f);
  chosen.compute(f);
  ASSERT_EQ(many.volume().size(), f.size());
  ASSERT_EQ(chosen.volume().size(), f.size());
  // Bit for bit: each cell is rounded the same in every triangulation.
  for (std::size_t i = 0; i < f.size(); ++i) {
    ASSERT_EQ(many.volume()[i], one.volume()[i]) << "particle " << i;
    ASSERT_EQ(chosen.volume()[i], one.volume()[i]) << "particle " << i;
  }
  EXPECT_NEAR(many.total_volume() / f.box.volume(), 1, 1e-9);

  // The cells of the particles next to each face between slabs, and of the
  // largest gas cell, against the brute-force cells.
  std::vector<std::size_t> picks{static_cast<std::size_t>(
      std::max_element(many.volume().begin(), many.volume().end()) - many.volume().begin())};
  for (std::size_t s = 0; s < kSlabs; ++s) {
    const double face = f.box.lx * static_cast<double>(s) / kSlabs;
    const auto distance = [&](std::size_t i) {
      double dx = f.x[i] - face, dy = 0;
      f.box.minimum_image(dx, dy);
      return std::abs(dx);
    };
    std::size_t nearest = 0;
    for (std::size_t i = 1; i < f.size(); ++i)
      if (distance(i) < distance(nearest)) nearest = i;
    picks.push_back(nearest);
  }
  for (std::size_t i : picks) {
    const double reference = test::brute_force_cell_volume(f, i, ZBoundary::walls);
    EXPECT_NEAR(many.volume()[i] / reference, 1, 1e-9) << "particle " << i;
  }

  const int threads = omp_get_max_threads();
  VoronoiVolumes two;
  two.set_slabs(kSlabs);
  omp_set_num_threads(2);
  two.compute(f);
  omp_set_num_threads(threads);
  EXPECT_EQ(two.volume(), many.volume());
}

}  // namespace
}  // namespace granvdw
