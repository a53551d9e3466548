#pragma once
// Small systems for physics tests: a few particles in a large box, far from
// the walls unless a test puts them there.
#include "granvdw/config.hpp"
#include "granvdw/params.hpp"
#include "simulation.hpp"
#include "state.hpp"

namespace granvdw::test {

inline Config isolated(double eps = 0.9, VdwModel vdw = VdwModel::off) {
  Config c;
  c.box.lx = c.box.ly = 20;
  c.box.lz = 20;
  c.drive.amplitude = 0;
  c.contact.restitution = eps;
  c.vdw.model = vdw;
  c.system.n_particles = 2;
  c.system.filling_fraction.reset();
  c.run.dt = 1e-6;
  return c;
}

inline State particles(std::size_t n) {
  State s;
  s.resize(n);
  return s;
}

// Head-on pair along x, centres `gap` apart surface to surface, closing at
// relative speed v.
inline State head_on_pair(const Params& p, double gap, double v) {
  State s = particles(2);
  const double xc = 0.5 * p.slab.lx, zc = 0.5 * p.slab.L;
  s.x = {xc - 0.5 * (p.particles.d + gap), xc + 0.5 * (p.particles.d + gap)};
  s.y = {0.5 * p.slab.ly, 0.5 * p.slab.ly};
  s.z = {zc, zc};
  s.vx = {0.5 * v, -0.5 * v};
  return s;
}

inline double separation(const State& s, const Params& p) {
  double dx = s.x[1] - s.x[0], dy = s.y[1] - s.y[0];
  Box{p.slab.lx, p.slab.ly, 0, 0}.minimum_image(dx, dy);
  const double dz = s.z[1] - s.z[0];
  return std::sqrt(dx * dx + dy * dy + dz * dz);
}

}  // namespace granvdw::test
