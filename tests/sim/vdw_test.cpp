// Van der Waals: the captured well depth (thesis table 2.1) and capture
// versus escape after a collision (thesis fig. 3.1).
#include <gtest/gtest.h>

#include <cmath>

#include "fixtures.hpp"

namespace granvdw {
namespace {

TEST(Vdw, WellDepthAndShiftedConstantMatchPhysicsMd) {
  Config c = test::isolated(0.9, VdwModel::shifted);
  c.vdw.h0 = 1e-10;  // docs/model.md 2.2's reference value
  const Params p = derive(c);
  EXPECT_NEAR(p.vdw.U0, 4.67e-15, 0.01e-15);
  const Vdw v(p.vdw, p.particles.d);
  // The shifted force integrates to U0 over [0, d/4] and stays constant in
  // overlap; the potential is continuous at contact and zero at the cut-off.
  double integral = 0;
  const int steps = 200000;
  for (int i = 0; i < steps; ++i) {
    // The force vanishes at h_cut itself; integrate up to just below it.
    const double h0 = p.vdw.h_cut * i / steps, h1 = std::nextafter(p.vdw.h_cut * (i + 1) / steps, 0.0);
    integral += (h1 - h0) * (v.force(h0) + 4 * v.force(0.5 * (h0 + h1)) + v.force(h1)) / 6;
  }
  EXPECT_NEAR(integral / p.vdw.U0, 1.0, 1e-9);
  EXPECT_NEAR(v.energy(0) / p.vdw.U0, -1.0, 1e-12);
  EXPECT_EQ(v.energy(p.vdw.h_cut), 0.0);
  EXPECT_EQ(v.force(-1e-7), v.force(0));
  EXPECT_NEAR(v.energy(-1e-8) - v.energy(0), -v.force(0) * 1e-8, 1e-12 * p.vdw.U0);
}

TEST(Vdw, OriginalForceIntegratesToTheSameWell) {
  Config c = test::isolated(0.9, VdwModel::original);
  c.vdw.h0 = 1e-9;
  const Params p = derive(c);
  const VdwParams& w = p.vdw;
  const Vdw v(w, p.particles.d);
  const double Hd = w.hamaker * p.particles.d;
  EXPECT_NEAR(v.energy(0) / w.U0, -1.0, 1e-12);
  EXPECT_NEAR(v.force(0), Hd / (24 * w.h0 * w.h0), 1e-20);
  EXPECT_NEAR(v.energy(2 * w.h0) - v.energy(w.h0), Hd / 24 * (1 / w.h0 - 1 / (2 * w.h0)), 1e-9 * w.U0);
}

// Two measures of the well depth a simulated approach from h = d/4 to contact
// captures, both over U0:
// - work: the force of step n acts while the gap runs between the midpoints
//   (h^{n-1} + h^n)/2 and (h^n + h^{n+1})/2, so this sum, cut at h = 0, is
//   exactly the kinetic energy the integrator gives the pair;
// - sampled: the area under the force curve as the samples trace it
//   (trapezoids between consecutive samples, down to the last one before
//   contact), the thesis's measure (its fig. 2.7): a steep spike jumped over
//   between two samples is missed.
struct Captured {
  double work, sampled;
};
Captured captured_fraction(VdwModel model, double dt, double h0) {
  Config c = test::isolated(0.9, model);
  c.vdw.h0 = h0;
  c.run.dt = dt;
  const Params p = derive(c);
  const Vdw v(p.vdw, p.particles.d);
  const double v0 = 0.01;  // m/s closing speed, the drive velocity A omega at A = 0.46 d
  Simulation sim(c, test::head_on_pair(p, p.vdw.h_cut * (1 - 1e-12), v0));
  double h_prev = test::separation(sim.state(), p) - p.particles.d, work = 0, sampled = 0;
  double h = h_prev;
  for (long n = 0; n < 100000000L; ++n) {
    sim.advance();
    const double h_next = test::separation(sim.state(), p) - p.particles.d;
    const double hi = std::min(0.5 * (h_prev + h), p.vdw.h_cut), lo = std::max(0.5 * (h + h_next), 0.0);
    if (hi > lo) work += v.force(h) * (hi - lo);
    if (h_next > 0) sampled += 0.5 * (v.force(h) + v.force(h_next)) * (h - h_next);
    if (h_next <= 0 && h <= 0) break;
    h_prev = h;
    h = h_next;
  }
  return {work / p.vdw.U0, sampled / p.vdw.U0};
}

TEST(Vdw, Table21CapturedWellDepth) {
  std::printf("\nThesis table 2.1: U_sim/U0, approach from d/4 to contact at 1 cm/s\n");
  std::printf("  dt [s]   original, h0 = 1 nm        shifted, h0 = 0.1 nm, c = 100\n");
  std::printf("           work         sampled       work         sampled\n");
  for (double dt : {1e-5, 1e-6, 1e-7}) {
    const Captured o = captured_fraction(VdwModel::original, dt, 1e-9);
    const Captured s = captured_fraction(VdwModel::shifted, dt, 1e-10);
    std::printf("  %.0e    %.4e   %.4e    %.7f    %.7f\n", dt, o.work, o.sampled, s.work, s.sampled);
    if (dt == 1e-6) {
      EXPECT_GE(s.work, 0.999);
      EXPECT_LE(s.work, 1.001);
      EXPECT_GE(s.sampled, 0.99);
    }
    if (dt >= 1e-6) {
      // The original force is not integrable at these steps: the samples miss
      // most of the well, and the energy the pair actually receives is off by
      // more than half of U0.
      EXPECT_LT(o.sampled, 0.5);
      EXPECT_GT(std::fabs(o.work - 1), 0.5);
    }
  }
}

// The default well (h0 = 0.2 nm, c = 100) at the larger steps validated for
// long runs (docs/validation.md, time step): an approach at the drive
// velocity must still receive U0 to 0.1 % (the error grows as the step: 8e-6 s
// gives 2e-3). The sampled area is printed, not tested: where the few samples
// of the contact spike fall moves it by ~1 % either way.
TEST(Vdw, DefaultWellIsCapturedAtLargerSteps) {
  for (const double dt : {1e-6, 2e-6, 4e-6}) {
    const Captured s = captured_fraction(VdwModel::shifted, dt, 2e-10);
    std::printf("shifted, h0 = 0.2 nm, dt %.0e s: work %.7f sampled %.7f\n", dt, s.work, s.sampled);
    EXPECT_NEAR(s.work, 1.0, 1e-3);
  }
}

// After a head-on collision a pair leaves with eps^2 of its kinetic energy at
// contact, KE0 + U0; it escapes only if that exceeds U0.
struct Outcome {
  bool bound;
  double final_gap, final_speed;
};
Outcome collide(double ke0_over_U0) {
  Config c = test::isolated(0.9, VdwModel::shifted);
  const Params p = derive(c);
  const double mu_red = 0.5 * p.particles.m, v0 = std::sqrt(2 * ke0_over_U0 * p.vdw.U0 / mu_red);
  Simulation sim(c, test::head_on_pair(p, 0.5 * p.vdw.h_cut, v0));
  for (int n = 0; n < 200000; ++n) sim.advance();
  const State& s = sim.state();
  const double gap = test::separation(s, p) - p.particles.d;
  return {gap < p.vdw.h_cut, gap, std::fabs(s.vx[1] - s.vx[0])};
}

TEST(Vdw, SlowPairIsCapturedAndComesToRestInContact) {
  // eps^2 (KE0 + U0) < U0 for KE0 < 0.235 U0 at eps = 0.9.
  const Outcome o = collide(0.1);
  EXPECT_TRUE(o.bound);
  EXPECT_LT(o.final_gap, 0.0) << "bound pair should end in (slight) overlap";
  const double v0 = std::sqrt(2 * 0.1 * derive(test::isolated(0.9, VdwModel::shifted)).vdw.U0 /
                              (0.5 * derive(test::isolated()).particles.m));
  EXPECT_LT(o.final_speed, 1e-3 * v0);
}

TEST(Vdw, FastPairEscapes) {
  const Outcome o = collide(1.0);  // eps^2 * 2 U0 = 1.62 U0 > U0
  EXPECT_FALSE(o.bound);
  // It leaves with less kinetic energy than it came with, but some: roughly
  // eps^2 (KE0 + U0) - U0 = 0.62 U0 (the constant overlap force of the
  // shifted well lowers the effective restitution slightly).
  const Params p = derive(test::isolated(0.9, VdwModel::shifted));
  const double ke_out = 0.5 * (0.5 * p.particles.m) * o.final_speed * o.final_speed;
  std::printf("escape: KE_out / U0 = %.4f (eps^2 (KE0 + U0) - U0 = 0.62)\n", ke_out / p.vdw.U0);
  EXPECT_GT(ke_out, 0.3 * p.vdw.U0);
  EXPECT_LT(ke_out, 0.62 * p.vdw.U0);
}

}  // namespace
}  // namespace granvdw
