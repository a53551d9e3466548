#include "granvdw/params.hpp"

#include <cmath>
#include <cstdio>

namespace granvdw {

double particle_mass(double d, double rho) { return rho * M_PI * d * d * d / 6; }

std::int64_t particles_for_filling(double phi, double d, double lx, double ly, double lz) {
  return std::llround(phi * lx * ly * lz / (M_PI * d * d * d / 6));
}

Params derive(const Config& c) {
  Params p{};
  p.d = c.particles.diameter;
  p.m = particle_mass(p.d, c.particles.density);
  p.contact = contact_params(c.contact.stiffness, c.contact.restitution, c.contact.wall_restitution, p.m);
  p.dt = c.run.dt;
  p.steps_per_collision = p.contact.t_contact / p.dt;
  p.vdw = vdw_params(c.vdw.model, c.vdw.hamaker, c.vdw.range, c.vdw.h0, c.vdw.shift_c, p.d);
  p.r_cut = c.vdw.model == VdwModel::off ? p.d : p.d + p.vdw.h_cut;

  p.lx = c.box.lx * p.d;
  p.ly = c.box.ly * p.d;
  p.L = c.box.lz * p.d;
  p.amplitude = c.drive.amplitude * p.d;
  p.omega = 2 * M_PI * c.drive.frequency;
  p.g = c.gravity.g;
  p.ramp_time = c.gravity.ramp_time;
  p.n = c.system.n_particles ? *c.system.n_particles
                             : particles_for_filling(c.system.filling_fraction.value_or(0), p.d, p.lx, p.ly, p.L);
  p.filling_fraction = p.n * (M_PI / 6) * p.d * p.d * p.d / (p.lx * p.ly * p.L);
  return p;
}

std::string describe(const Params& p) {
  char buf[2048];
  std::snprintf(buf, sizeof buf,
                "  N                   = %lld\n"
                "  filling fraction    = %.5f\n"
                "  m                   = %.4e kg\n"
                "  mu_pair             = %.4e kg/s  (eps = %.4f)\n"
                "  mu_wall             = %.4e kg/s  (eps_w = %.4f)\n"
                "  t_c                 = %.4e s\n"
                "  steps per collision = %.1f\n"
                "  vdW model           = %s\n"
                "  U0 (well depth)     = %.4e J\n"
                "  shifted-force A_s   = %.4e J m  (range d/c = %.3e m)\n"
                "  E_vib = m(A w)^2/2  = %.4e J\n"
                "  interaction range   = %.4e m\n",
                static_cast<long long>(p.n), p.filling_fraction, p.m, p.contact.mu_pair, p.contact.eps_pair,
                p.contact.mu_wall, p.contact.eps_wall, p.contact.t_contact, p.steps_per_collision,
                to_string(p.vdw.model), p.vdw.U0, p.vdw.A_s, p.d / p.vdw.shift_c, 0.5 * p.m * p.amplitude * p.omega * p.amplitude * p.omega, p.r_cut);
  return buf;
}

}  // namespace granvdw
