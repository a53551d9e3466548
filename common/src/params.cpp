#include "granvdw/params.hpp"

#include <cmath>
#include <cstdio>

namespace granvdw {

double particle_mass(double d, double rho) { return rho * M_PI * d * d * d / 6; }

double dashpot_from_restitution(double eps, double m_eff, double k) {
  const double le = std::log(eps);
  return -2 * le * std::sqrt(m_eff * k) / std::sqrt(M_PI * M_PI + le * le);
}

double restitution_from_dashpot(double mu, double m_eff, double k) {
  const double gamma = mu / (2 * m_eff), w2 = k / m_eff - gamma * gamma;
  return w2 > 0 ? std::exp(-M_PI * gamma / std::sqrt(w2)) : 0.0;
}

double contact_time(double mu, double m_eff, double k) {
  const double gamma = mu / (2 * m_eff);
  return M_PI / std::sqrt(k / m_eff - gamma * gamma);
}

std::int64_t particles_for_filling(double phi, double d, double lx, double ly, double lz) {
  return std::llround(phi * lx * ly * lz / (M_PI * d * d * d / 6));
}

Params derive(const Config& c) {
  Params p{};
  p.d = c.particles.diameter;
  p.m = particle_mass(p.d, c.particles.density);
  p.k = c.contact.stiffness;
  p.eps_pair = c.contact.restitution;
  p.mu_pair = dashpot_from_restitution(p.eps_pair, p.m / 2, p.k);
  p.mu_wall = c.contact.wall_restitution ? dashpot_from_restitution(*c.contact.wall_restitution, p.m, p.k)
                                         : p.mu_pair;
  p.eps_wall = restitution_from_dashpot(p.mu_wall, p.m, p.k);
  p.t_contact = contact_time(p.mu_pair, p.m / 2, p.k);
  p.dt = c.run.dt;
  p.steps_per_collision = p.t_contact / p.dt;

  p.vdw = c.vdw.model;
  p.hamaker = c.vdw.model == VdwModel::off ? 0.0 : c.vdw.hamaker;
  p.h_cut = c.vdw.range.value_or(0.25 * p.d);
  p.h0 = c.vdw.h0;
  p.shift_c = c.vdw.shift_c;
  // Well depth from contact to the cut-off (physics.md 2.2), generalised to
  // any range: plateau part H d/(24 h0) plus the 1/h^2 part up to h_cut.
  p.U0 = p.hamaker * p.d / (24 * p.h0) + p.hamaker * p.d / 24 * (1 / p.h0 - 1 / p.h_cut);
  // A_s from integral_0^{h_cut} A_s/(h + d/c)^2 dh = U0.
  const double a = p.d / p.shift_c;
  p.A_shift = p.U0 / (1 / a - 1 / (p.h_cut + a));
  p.r_cut = c.vdw.model == VdwModel::off ? p.d : p.d + p.h_cut;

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
                static_cast<long long>(p.n), p.filling_fraction, p.m, p.mu_pair, p.eps_pair, p.mu_wall,
                p.eps_wall, p.t_contact, p.steps_per_collision, to_string(p.vdw), p.U0, p.A_shift,
                p.d / p.shift_c, 0.5 * p.m * p.amplitude * p.omega * p.amplitude * p.omega, p.r_cut);
  return buf;
}

}  // namespace granvdw
