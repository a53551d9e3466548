// The fast force kernels (sim/forces.cpp) against the plain all-pairs
// reference (sim/reference_forces.hpp) on a dense slab: overlapping pairs,
// pairs within the vdW range, particles pressed into both walls, dashpots
// acting with partial open shares. Forces, dissipated power and wall power
// per particle agree to 1e-12 of the magnitude of the terms summed, on 1 and
// 2 threads, for the load-time choice of clone and, in the executables
// built with one clone each (tests/sim/CMakeLists.txt), for every clone.
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

#include "fixtures.hpp"
#include "init.hpp"
#include "reference_forces.hpp"

#if defined(GRANVDW_CLONE_AVX512F)
#define GRANVDW_SUITE ReferenceForcesAvx512f
#elif defined(GRANVDW_CLONE_AVX2)
#define GRANVDW_SUITE ReferenceForcesAvx2
#elif defined(GRANVDW_CLONE_BASELINE)
#define GRANVDW_SUITE ReferenceForcesBaseline
#else
#define GRANVDW_SUITE ReferenceForces
#endif
#define CLONE_TEST(suite, name) TEST(suite, name)  // expands GRANVDW_SUITE

namespace granvdw {
namespace {

constexpr double kTolerance = 1e-12;

// Six fcc layers whose outer ones touch the walls (at t = 0 the bottom wall
// is at z = 0 and moving), N = 2400 (above the serial cut-off), every
// coordinate jittered by up to 0.03 d, speeds up to 0.2 m/s (20 times the
// wall's) and previous accelerations up to 1000 m/s^2 (for the predicted
// dashpot velocity).
Config slab_config(VdwModel vdw) {
  Config c;
  c.box.lx = 40;
  c.box.ly = 10;
  c.box.lz = 1 + 5 * std::sqrt(2.0 / 3.0) + 1e-9;
  c.vdw.model = vdw;
  c.vdw.h0 = vdw == VdwModel::original ? 1e-9 : c.vdw.h0;
  c.system.n_particles = 2400;
  c.system.filling_fraction.reset();
  return c;
}

State dense_slab(const Config& c) {
  const Params p = derive(c);
  State s = test::particles(static_cast<std::size_t>(p.system.n));
  place_crystal(s, s.size(), Lattice::fcc, p);
  std::mt19937_64 rng(7);
  const double d = p.particles.d;
  std::uniform_real_distribution<double> jitter(-0.03 * d, 0.03 * d), speed(-0.2, 0.2), acc(-1e3, 1e3);
  for (std::size_t i = 0; i < s.size(); ++i) {
    s.x[i] = Box::wrap(s.x[i] + jitter(rng), p.slab.lx);
    s.y[i] = Box::wrap(s.y[i] + jitter(rng), p.slab.ly);
    s.z[i] += jitter(rng);
    for (auto* v : {&s.vx, &s.vy, &s.vz}) (*v)[i] = speed(rng);
    for (auto* a : {&s.ax, &s.ay, &s.az}) (*a)[i] = acc(rng);
  }
  return s;
}

// What the slab holds, so that the test cannot pass on an easy case.
struct Coverage {
  int overlaps = 0, bonds = 0, partial = 0, walls = 0;
};
Coverage coverage(const ForceField& ff, const State& s, const Walls& w, double dt) {
  Coverage c;
  const Box box{w.lx, w.ly, w.zlo, w.zhi};
  for (std::size_t i = 0; i < s.size(); ++i) {
    for (std::size_t j = i + 1; j < s.size(); ++j) {
      double dx = s.x[j] - s.x[i], dy = s.y[j] - s.y[i];
      const double dz = s.z[j] - s.z[i];
      box.minimum_image(dx, dy);
      const double r = std::sqrt(dx * dx + dy * dy + dz * dz), h = r - ff.d;
      c.overlaps += h < 0;
      c.bonds += h > 0 && h < ff.vdw.h_cut;
      const double ux = (s.vx[j] + 0.5 * dt * s.ax[j]) - (s.vx[i] + 0.5 * dt * s.ax[i]);
      const double uy = (s.vy[j] + 0.5 * dt * s.ay[j]) - (s.vy[i] + 0.5 * dt * s.ay[i]);
      const double uz = (s.vz[j] + 0.5 * dt * s.az[j]) - (s.vz[i] + 0.5 * dt * s.az[i]);
      const double share = contact_fraction(h, (ux * dx + uy * dy + uz * dz) / r, dt);
      c.partial += share > 0 && share < 1;
    }
    c.walls += s.z[i] - w.zlo < 0.5 * ff.d || w.zhi - s.z[i] < 0.5 * ff.d;
  }
  return c;
}

double worst = 0;  // largest |fast - ref| / scale seen, for the log

void expect_close(double fast, double ref, double scale, const char* what, std::size_t i) {
  if (scale > 0) worst = std::max(worst, std::fabs(fast - ref) / scale);
  EXPECT_LE(std::fabs(fast - ref), kTolerance * scale) << what << " of particle " << i << ": " << fast << " vs "
                                                       << ref << " (scale " << scale << ")";
}

struct Fast {
  std::vector<double> sums, p_diss, p_wall;  // as in ForceBuffers
  State state;  // in the kernel's (cell) order
  Walls walls;
  ForceField ff;
};
// sweep_share: 0 takes the fused sweep, 2 the two passes (ForceBuffers).
Fast fast_forces(const Config& c, int threads, double sweep_share) {
  omp_set_num_threads(threads);
  Simulation sim(c, dense_slab(c));
  sim.set_sweep_share(sweep_share);
  sim.compute(false);
  omp_set_num_threads(omp_get_num_procs());
  const ForceBuffers& f = sim.forces();
  return {f.sums, f.p_diss, f.p_wall, sim.state(), sim.walls(), ForceField(sim.params())};
}

void compare_with_reference(VdwModel vdw, double sweep_share) {
  const Config c = slab_config(vdw);
  const Fast one = fast_forces(c, 1, sweep_share), two = fast_forces(c, 2, sweep_share);
  const ReferenceForces ref = reference_forces(one.ff, one.state, one.walls, c.run.dt);
  const Coverage cov = coverage(one.ff, one.state, one.walls, c.run.dt);
  std::printf("%s: %d overlaps, %d pairs in the vdW range, %d partial open shares, %d wall contacts\n",
              to_string(vdw), cov.overlaps, cov.bonds, cov.partial, cov.walls);
  EXPECT_GT(cov.overlaps, 1000);
  EXPECT_GT(cov.bonds, 1000);
  EXPECT_GT(cov.partial, 3);
  EXPECT_GT(cov.walls, 100);
  for (std::size_t i = 0; i < one.state.size(); ++i) {
    const double* f = one.sums.data() + kTermLanes * i;
    expect_close(f[0], ref.fx[i], ref.scale[i], "F_x", i);
    expect_close(f[1], ref.fy[i], ref.scale[i], "F_y", i);
    expect_close(f[2], ref.fz[i], ref.scale[i], "F_z", i);
    expect_close(one.p_diss[i], ref.p_diss[i], ref.p_diss[i], "dissipated power", i);
    expect_close(one.p_wall[i], ref.p_wall[i], ref.scale[i] * std::fabs(one.walls.velocity), "wall power", i);
    for (std::size_t axis = 0; axis < 3; ++axis)
      ASSERT_EQ(f[axis], two.sums[kTermLanes * i + axis]) << "1 vs 2 threads, particle " << i;
    ASSERT_EQ(one.p_diss[i], two.p_diss[i]) << "1 vs 2 threads, particle " << i;
    ASSERT_EQ(one.p_wall[i], two.p_wall[i]) << "1 vs 2 threads, particle " << i;
  }
  std::printf("largest deviation from the reference: %.3g of the terms' magnitude\n", worst);
}

CLONE_TEST(GRANVDW_SUITE, ShiftedVdwSlabMatchesReference) {
#if defined(GRANVDW_CLONE_AVX512F)
  if (!__builtin_cpu_supports("avx512f")) GTEST_SKIP() << "this CPU has no AVX-512";
#elif defined(GRANVDW_CLONE_AVX2)
  if (!__builtin_cpu_supports("avx2")) GTEST_SKIP() << "this CPU has no AVX2";
#endif
  for (const double sweep_share : {0.0, 2.0}) compare_with_reference(VdwModel::shifted, sweep_share);
}

CLONE_TEST(GRANVDW_SUITE, OriginalVdwSlabMatchesReference) {
#if defined(GRANVDW_CLONE_AVX512F)
  if (!__builtin_cpu_supports("avx512f")) GTEST_SKIP() << "this CPU has no AVX-512";
#elif defined(GRANVDW_CLONE_AVX2)
  if (!__builtin_cpu_supports("avx2")) GTEST_SKIP() << "this CPU has no AVX2";
#endif
  for (const double sweep_share : {0.0, 2.0}) compare_with_reference(VdwModel::original, sweep_share);
}

}  // namespace
}  // namespace granvdw
