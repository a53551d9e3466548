// Restitution measured from simulated collisions (docs/model.md 2.1, 2.3, 3).
#include <gtest/gtest.h>

#include <cmath>

#include "fixtures.hpp"

namespace granvdw {
namespace {

// `phase` in [0, 1) shifts the moment of first contact within a time step.
double pair_restitution(double eps, double dt, double phase = 0) {
  Config c = test::isolated(eps);
  c.run.dt = dt;
  const Params p = derive(c);
  const double v = 0.05;  // m/s, a brisk gas collision
  Simulation sim(c, test::head_on_pair(p, 0.01 * p.particles.d + phase * v * dt, v));
  bool touched = false;
  for (int n = 0; n < 2000000; ++n) {
    sim.advance();
    const double r = test::separation(sim.state(), p);
    if (r < p.particles.d) touched = true;
    if (touched && r > 1.02 * p.particles.d) break;
  }
  EXPECT_TRUE(touched);
  const State s = sim.state_by_id();
  return (s.vx[1] - s.vx[0]) / v;  // v_rel after / v_rel before
}

class PairRestitution : public ::testing::TestWithParam<double> {};

TEST_P(PairRestitution, MatchesTargetWithinHalfPercent) {
  const double eps = GetParam();
  const double measured = pair_restitution(eps, 1e-6);
  std::printf("pair: target %.4f measured %.6f (%.3f %%)\n", eps, measured, 100 * (measured / eps - 1));
  EXPECT_NEAR(measured / eps, 1.0, 0.005);
}

INSTANTIATE_TEST_SUITE_P(Thesis, PairRestitution, ::testing::Values(0.6, 0.9, 0.99));

TEST(PairRestitution, IndependentOfWhereContactFallsInTheStep) {
  // Charging the dashpot for whole steps would make eps swing by ~0.6 % at
  // eps = 0.6 as the first contact moves within a step; the contact-fraction
  // weighting keeps the swing far below that.
  double lo = 1, hi = 0;
  for (int k = 0; k < 8; ++k) {
    const double e = pair_restitution(0.6, 1e-6, k / 8.0);
    lo = std::min(lo, e);
    hi = std::max(hi, e);
  }
  std::printf("pair eps over 8 contact phases: %.6f .. %.6f\n", lo, hi);
  EXPECT_LT(hi - lo, 3e-4);
  EXPECT_NEAR(0.5 * (lo + hi), 0.6, 6e-4);
}

TEST(PairRestitution, ConvergesWithDt) {
  // Bias at dt = 4e-6 (31 steps per collision) exceeds the one at 1e-6.
  const double coarse = std::fabs(pair_restitution(0.6, 4e-6, 0.3) - 0.6);
  const double fine = std::fabs(pair_restitution(0.6, 1e-6, 0.3) - 0.6);
  std::printf("pair |eps - 0.6|: dt 4e-6 %.2e, dt 1e-6 %.2e\n", coarse, fine);
  EXPECT_LT(fine, coarse);
  EXPECT_LT(fine, 3e-4);
}

// A particle falling onto the bottom wall; the wall may move. Returns the
// restitution relative to the wall's velocity at entry and exit.
double wall_restitution(double eps, double amplitude_d, double dt = 1e-6) {
  Config c = test::isolated(0.9);
  c.run.dt = dt;
  c.contact.wall_restitution = eps;
  c.drive.amplitude = amplitude_d;
  c.system.n_particles = 1;
  const Params p = derive(c);
  State s = test::particles(1);
  s.x = {0.5 * p.slab.lx};
  s.y = {0.5 * p.slab.ly};
  s.z = {0.5 * p.particles.d + 1e-9};  // contact starts at t = 0, where the wall is fastest
  s.vz = {-0.02};
  Simulation sim(c, s);
  const Drive drive{p.drive.amplitude, p.drive.omega, p.slab.L};
  // Velocities are read in free flight, before the dashpot starts to act and
  // once the gap exceeds 0.02 d; the wall's at entry and exit.
  const double v_in = s.vz[0];
  double w_in = 0, w_out = 0;
  bool touched = false, left = false;
  for (long n = 0; n < static_cast<long>(0.1 / dt); ++n) {
    const double t = sim.time();
    const double gap = sim.state().z[0] - drive.bottom(t) - 0.5 * p.particles.d;
    if (!touched && gap < 0) {
      touched = true;
      w_in = drive.velocity(t);
    }
    if (touched && !left && gap > 0) {
      left = true;
      w_out = drive.velocity(t);
    }
    if (left && gap > 0.02 * p.particles.d) return -(sim.state().vz[0] - w_out) / (v_in - w_in);
    sim.advance();
  }
  ADD_FAILURE() << "particle never left the wall";
  return 0;
}

class WallRestitution : public ::testing::TestWithParam<double> {};

TEST_P(WallRestitution, RestingWall) {
  const double eps = GetParam(), measured = wall_restitution(eps, 0.0);
  std::printf("resting wall: target %.4f measured %.6f\n", eps, measured);
  EXPECT_NEAR(measured / eps, 1.0, 0.005);
}

TEST_P(WallRestitution, MovingWall) {
  const double eps = GetParam(), measured = wall_restitution(eps, 0.46);
  std::printf("moving wall (A = 0.46 d, 50 Hz): target %.4f measured %.6f\n", eps, measured);
  EXPECT_NEAR(measured / eps, 1.0, 0.005);
}

INSTANTIATE_TEST_SUITE_P(Thesis, WallRestitution, ::testing::Values(0.6, 0.9, 0.99));

TEST(WallRestitution, DefaultWallDashpotGivesThesisValue) {
  // mu_w = mu_pair acting on the full mass: eps_w = 0.928 for eps = 0.9.
  Config c = test::isolated(0.9);
  c.system.n_particles = 1;
  const double eps_w = derive(c).contact.eps_wall;
  EXPECT_NEAR(eps_w, 0.928, 5e-4);
  c.contact.wall_restitution = eps_w;
  EXPECT_NEAR(wall_restitution(eps_w, 0.0), eps_w, 0.005 * eps_w);
}

// A larger step for long runs (docs/validation.md, time step): 2e-6 s leaves
// 63 steps per contact (t_c = 1.26e-4 s). What a collision does to the gas is
// the share of energy it takes, 1 - eps^2: that must stay within 1 % of its
// target over every impact phase on the time grid, for pairs and for the
// walls, resting or driven. (4e-6 s misses by 1.3 % at eps = 0.9: not
// validated.)
double loss_error(double measured, double eps) { return (1 - measured * measured) / (1 - eps * eps) - 1; }

constexpr double kLargerStep = 2e-6;

TEST(TimeStep, PairLossOverContactPhases) {
  for (const double dt : {1e-6, kLargerStep})
    for (const double eps : {0.6, 0.9}) {
      double lo = 1, hi = 0;
      for (int k = 0; k < 8; ++k) {
        const double e = pair_restitution(eps, dt, k / 8.0);
        lo = std::min(lo, e);
        hi = std::max(hi, e);
      }
      std::printf("dt %.0e s: pair eps %.2f over 8 phases %.6f .. %.6f\n", dt, eps, lo, hi);
      EXPECT_NEAR(loss_error(lo, eps), 0.0, 0.01);
      EXPECT_NEAR(loss_error(hi, eps), 0.0, 0.01);
    }
}

TEST(TimeStep, WallLoss) {
  for (const double dt : {1e-6, kLargerStep})
    for (const double amplitude : {0.0, 0.46}) {
      const double e = wall_restitution(0.9, amplitude, dt);
      std::printf("dt %.0e s: wall eps 0.9 at A = %.2f d: %.6f\n", dt, amplitude, e);
      EXPECT_NEAR(loss_error(e, 0.9), 0.0, 0.01);
    }
}

}  // namespace
}  // namespace granvdw
