// Energy conservation without dissipation and the energy balance with it
// (kinetic + elastic + vdW; E(t) - E(0) = wall work - dissipated energy).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "fixtures.hpp"
#include "init.hpp"

namespace granvdw {
namespace {

Config gas(double eps, double amplitude) {
  Config c;
  c.box.lx = c.box.ly = 12;
  c.box.lz = 10;
  c.system.filling_fraction = 0.2;  // N = 288
  c.contact.restitution = eps;
  c.drive.amplitude = amplitude;
  c.init.speed = 0.02;
  return c;
}

struct Series {
  std::vector<Thermo> rows;
};
Series run(const Config& c, int steps, int every) {
  const Params p = derive(c);
  Simulation sim(c, make_initial_state(c, p).state);
  Series s;
  for (int n = 0; n <= steps; ++n) {
    const bool m = n % every == 0;
    sim.compute(m);
    if (m) s.rows.push_back(sim.thermo());
    sim.move();
  }
  return s;
}

TEST(Energy, ConservedWithoutDissipationOrDrive) {
  const Series s = run(gas(1.0, 0.0), 100000, 1000);
  const double e0 = s.rows.front().total;
  double worst = 0, bonds = 0, contacts = 0;
  for (const auto& t : s.rows) {
    worst = std::max(worst, std::fabs(t.total - e0) / e0);
    bonds += t.bonds;
    contacts += t.pair_contacts + t.wall_contacts;
    EXPECT_EQ(t.dissipated, 0.0);
  }
  std::printf("eps = 1, fixed walls, 1e5 steps: max |E - E0|/E0 = %.2e (mean bonds %.1f, contacts %.1f)\n",
              worst, bonds / s.rows.size(), contacts / s.rows.size());
  EXPECT_GT(contacts, 0) << "the test must exercise contacts";
  EXPECT_GT(bonds, 0) << "the test must exercise the vdW well";
  EXPECT_LT(worst, 1e-4);
}

TEST(Energy, BalanceWithDrivingAndDissipation) {
  const Series s = run(gas(0.9, 0.46), 100000, 1000);
  const Thermo& a = s.rows.front();
  double worst = 0;
  for (const auto& t : s.rows) {
    const double lhs = t.total - a.total, rhs = t.wall_work - t.dissipated;
    worst = std::max(worst, std::fabs(lhs - rhs) / t.dissipated);
  }
  const Thermo& b = s.rows.back();
  std::printf("driven, eps = 0.9: W = %.4e J, D = %.4e J, E - E0 = %.4e J, worst residual / D = %.2e\n",
              b.wall_work, b.dissipated, b.total - a.total, worst);
  EXPECT_GT(b.dissipated, 0.5 * a.kinetic) << "the run must dissipate a substantial energy";
  EXPECT_GT(b.wall_work, 0.0);
  EXPECT_LT(worst, 1e-3);
}

}  // namespace
}  // namespace granvdw
