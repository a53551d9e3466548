#include "granvdw/params.hpp"

#include <cmath>
#include <cstdio>

namespace granvdw {

double particle_mass(double d, double rho) { return rho * M_PI * d * d * d / 6; }

std::int64_t particles_for_filling(double phi, double d, double lx, double ly, double lz) {
  return std::llround(phi * lx * ly * lz / (M_PI * d * d * d / 6));
}

Params derive(const Config& c) {
  Params p;
  const double d = c.particles.diameter;
  p.particles = {d, particle_mass(d, c.particles.density)};
  p.contact = contact_params(c.contact.stiffness, c.contact.restitution, c.contact.wall_restitution, p.particles.m,
                             c.contact.damping_mass);
  p.vdw = vdw_params(c.vdw.model, c.vdw.hamaker, c.vdw.range, c.vdw.h0, c.vdw.shift_c, d);
  p.r_cut = c.vdw.model == VdwModel::off ? d : d + p.vdw.h_cut;
  p.slab = {c.box.lx * d, c.box.ly * d, c.box.lz * d};
  p.drive = {c.drive.amplitude * d, 2 * M_PI * c.drive.frequency};
  p.gravity = {c.gravity.g, c.gravity.ramp_time};
  p.run = {c.run.dt, p.contact.t_contact / c.run.dt};
  const SlabParams& b = p.slab;
  p.system.n = c.system.n_particles ? *c.system.n_particles
                                    : particles_for_filling(c.system.filling_fraction.value_or(0), d, b.lx, b.ly, b.L);
  p.system.filling_fraction = p.system.n * (M_PI / 6) * d * d * d / (b.lx * b.ly * b.L);
  return p;
}

std::string describe(const Params& p) {
  const double m = p.particles.m;
  char buf[2048];
  std::snprintf(buf, sizeof buf,
                "  N                   = %lld\n"
                "  filling fraction    = %.5f\n"
                "  m                   = %.4e kg\n"
                "  damping mass        = %s\n"
                "  mu_pair             = %.4e kg/s  (eps = %.4f)\n"
                "  mu_wall             = %.4e kg/s  (eps_w = %.4f)\n"
                "  t_c                 = %.4e s\n"
                "  steps per collision = %.1f\n"
                "  vdW model           = %s\n"
                "  U0 (well depth)     = %.4e J\n"
                "  shifted-force A_s   = %.4e J m  (range d/c = %.3e m)\n"
                "  E_vib = m(A w)^2/2  = %.4e J\n"
                "  interaction range   = %.4e m\n",
                static_cast<long long>(p.system.n), p.system.filling_fraction, m, to_string(p.contact.convention),
                p.contact.mu_pair, p.contact.eps_pair, p.contact.mu_wall, p.contact.eps_wall, p.contact.t_contact,
                p.run.steps_per_collision, to_string(p.vdw.model), p.vdw.U0, p.vdw.A_s, p.particles.d / p.vdw.shift_c,
                0.5 * m * p.drive.amplitude * p.drive.omega * p.drive.amplitude * p.drive.omega, p.r_cut);
  return buf;
}

}  // namespace granvdw
