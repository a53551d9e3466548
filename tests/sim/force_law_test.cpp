// The force law is the derivative of the energies thermo reports: F_n = dU/dh
// for the spring and both vdW forms (contact_law.hpp's sign convention: the
// force on the gap, -F_n, is -dU/dh), and the kernel's force on a particle
// is -dE/dr of the slab's elastic plus vdW energy, both by central
// differences. And measuring a step (thermo, frames) leaves the trajectory
// bit for bit as it is.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "fixtures.hpp"
#include "granvdw/contact_law.hpp"
#include "granvdw/vdw.hpp"
#include "init.hpp"
#include "reference_forces.hpp"

namespace granvdw {
namespace {

Config model(VdwModel vdw) {
  Config c = test::isolated(0.9, vdw);
  if (vdw == VdwModel::original) c.vdw.h0 = 1e-9;
  return c;
}

TEST(ForceLaw, NormalForceIsTheGapDerivativeOfTheEnergy) {
  for (const VdwModel m : {VdwModel::shifted, VdwModel::original, VdwModel::off}) {
    const Params p = derive(model(m));
    const double d = p.particles.d, k = p.contact.k;
    const Vdw vdw(p.vdw, d);
    const auto energy = [&](double h) { return spring_energy(h, k) + vdw.energy(h); };
    // Overlaps, the plateau of the original form, the 1/h^2 tail; away from
    // h = 0 and h_cut, where the force has kinks or a jump.
    for (const double h_d : {-0.02, -3e-3, -1e-5, 3e-6, 4e-5, 1e-3, 0.02, 0.1, 0.2, 0.24}) {
      const double h = h_d * d, step = 1e-4 * std::fabs(h);
      const double fd = (energy(h + step) - energy(h - step)) / (2 * step);
      const double fn = normal_force(h, 0.0, 0.0, k, p.contact.mu_pair, vdw.force(h));
      EXPECT_NEAR(fn, fd, 1e-6 * std::fabs(fn)) << to_string(m) << ", h = " << h_d << " d";
    }
  }
}

// A small jittered fcc slab at rest (no dashpot force), touching both walls.
struct Slab {
  Config config;
  State state;
};
Slab resting_slab(VdwModel vdw) {
  Slab out{model(vdw), {}};
  Config& c = out.config;
  c.box.lx = 14;
  c.box.ly = 6;
  c.box.lz = 1 + 3 * std::sqrt(2.0 / 3.0) + 1e-9;  // four layers, the outer ones at the walls
  c.system.n_particles = 300;
  const Params p = derive(c);
  out.state = test::particles(300);
  place_crystal(out.state, 300, Lattice::fcc, p);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> jitter(-0.02 * p.particles.d, 0.02 * p.particles.d);
  for (std::size_t i = 0; i < 300; ++i) {
    out.state.x[i] = Box::wrap(out.state.x[i] + jitter(rng), p.slab.lx);
    out.state.y[i] = Box::wrap(out.state.y[i] + jitter(rng), p.slab.ly);
    out.state.z[i] += jitter(rng);
  }
  return out;
}

double potential_energy(const Config& c, const State& s) {
  Simulation sim(c, s);
  sim.compute(true);
  return sim.thermo().elastic + sim.thermo().vdw;
}

void expect_force_is_minus_gradient(VdwModel vdw) {
  const Slab slab = resting_slab(vdw);
  Simulation sim(slab.config, slab.state);
  sim.compute(false);
  const State& s = sim.state();  // cell order: the forces' order
  const ReferenceForces ref = reference_forces(ForceField(sim.params()), s, sim.walls(), slab.config.run.dt);
  const double step = 1e-10;  // m
  for (const std::size_t i : {0u, 17u, 64u, 150u, 299u}) {
    for (std::size_t axis = 0; axis < 3; ++axis) {
      State plus = s, minus = s;
      (*plus.fields()[axis])[i] += step;
      (*minus.fields()[axis])[i] -= step;
      const double fd = -(potential_energy(slab.config, plus) - potential_energy(slab.config, minus)) / (2 * step);
      EXPECT_NEAR(sim.forces().sums[kTermLanes * i + axis], fd, 1e-6 * ref.scale[i])
          << to_string(vdw) << ", particle " << i << ", axis " << axis;
    }
  }
}

TEST(ForceLaw, KernelForceIsMinusGradientOfSlabEnergy) {
  expect_force_is_minus_gradient(VdwModel::shifted);
  expect_force_is_minus_gradient(VdwModel::original);
}

// The same run measured every step, every 7th or never: the measured step
// (compute then move) and the fused one (advance) must give the same state.
State run_measuring(int every) {
  Config c;
  c.box.lx = 24;
  c.box.ly = 10;
  c.box.lz = 8;
  c.drive.amplitude = 0.6;
  c.init.mode = InitMode::crystal;
  c.system.filling_fraction = 0.25;
  const Params p = derive(c);
  Simulation sim(c, make_initial_state(c, p).state);
  for (int n = 0; n < 800; ++n) sim.advance(every > 0 && n % every == 0);
  if (every > 0) {
    EXPECT_GT(sim.thermo().pair_contacts, 0);
  }
  return sim.state();
}

TEST(ForceLaw, MeasuringStepsDoesNotChangeTheTrajectory) {
  const State never = run_measuring(0), often = run_measuring(7), always = run_measuring(1);
  for (const State* other : {&often, &always}) {
    const auto a = never.fields(), b = other->fields();
    for (std::size_t f = 0; f < a.size(); ++f)
      for (std::size_t i = 0; i < never.size(); ++i) ASSERT_EQ((*a[f])[i], (*b[f])[i]) << "field " << f << ", " << i;
  }
}

}  // namespace
}  // namespace granvdw
