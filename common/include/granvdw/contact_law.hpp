#pragma once
// The normal contact law of pairs and walls: a linear spring-dashpot
// (docs/model.md 2.1, 2.3; thesis eqs. 2.3, 2.5), the share of a step a contact
// is open (docs/model.md 3), and the restitution <-> dashpot conversion.
//
// Sign convention. n is the unit vector from particle i towards its partner:
// n = r_ij / r for a pair (r_ij = r_j - r_i), n = -z for the bottom wall,
// n = +z for the top wall. h is the surface gap (r - d for a pair, the
// centre's distance to the wall minus d/2 for a wall), delta = -h the
// overlap, v_n = (v_partner - v_i) . n the rate of change of h. Every force
// below is the component along n of the force ON i (positive: towards the
// partner, attraction); the partner gets the opposite. For h < 0:
//
//     F_n = -k delta + mu v_n = k h + mu v_n                    (Cundall & Strack)
//
// so the spring pushes i away from its partner and the dashpot opposes the
// approach (v_n < 0 while closing). No clamping of the small tensile force
// at the end of a collision: the restitution formula below is exact for the
// unclamped model. Walls use the same law with the wall's velocity as the
// partner's, and m_eff = m in the conversion.
//
// Restitution. A head-on contact is a damped oscillator of effective mass
// m_eff (m/2 for a pair, m for a wall): omega0^2 = k/m_eff,
// gamma = mu/(2 m_eff), omega = sqrt(omega0^2 - gamma^2), it lasts
// t_c = pi/omega and ends with eps = exp(-pi gamma / omega), hence
//
//     mu = -2 ln(eps) sqrt(m_eff k) / sqrt(pi^2 + ln(eps)^2)
//
// References: P. A. Cundall and O. D. L. Strack, Geotechnique 29, 47 (1979),
// doi:10.1680/geot.1979.29.1.47 (the linear spring-dashpot);
// J. Schaefer, S. Dippel and D. E. Wolf, J. Phys. I France 6, 5 (1996),
// doi:10.1051/jp1:1996129 (eps(gamma) and t_c of the linear dashpot);
// Q. Bai, thesis, Goettingen 2018, eqs. 2.3, 2.5, 2.14-2.17 (with the
// corrections of docs/model.md 7).
#include <cmath>
#include <optional>

namespace granvdw {

// Which mass converts the configured restitution eps into the dashpot: the
// two readings of the thesis's calibration (docs/model.md, "Two readings").
//   reduced:  mu_pair from eps with m_eff = m/2, so eps is the pair's
//             restitution (0.9 -> eps_wall 0.928 with the shared dashpot);
//   particle: the thesis's eq. 2.13 read literally, mu from eps with the
//             particle mass m, one mu for pairs and walls (eq. 2.5): eps is
//             then the wall's restitution and a pair's is lower (0.9 -> 0.8615).
enum class DampingMass { reduced, particle };

// The contact part of the parameters: one spring for pairs and walls, a
// dashpot for each, and what they give.
struct ContactParams {
  double k = 0;                       // N/m, pairs and walls
  double mu_pair = 0, mu_wall = 0;    // dashpots, kg/s
  double eps_pair = 0, eps_wall = 0;  // restitution coefficients they give
  double t_contact = 0;               // pair collision time pi/omega, s
  DampingMass convention = DampingMass::reduced;
};

// Dashpot coefficient giving restitution eps for effective mass m_eff.
inline double dashpot_from_restitution(double eps, double m_eff, double k) {
  const double le = std::log(eps);
  return -2 * le * std::sqrt(m_eff * k) / std::sqrt(M_PI * M_PI + le * le);
}

// Restitution of a dashpot mu on effective mass m_eff (inverse of the above);
// 0 for an overdamped contact, which never separates by itself.
inline double restitution_from_dashpot(double mu, double m_eff, double k) {
  const double gamma = mu / (2 * m_eff), w2 = k / m_eff - gamma * gamma;
  return w2 > 0 ? std::exp(-M_PI * gamma / std::sqrt(w2)) : 0.0;
}

// Collision time pi/omega of the damped oscillator (NaN if overdamped).
inline double contact_time(double mu, double m_eff, double k) {
  const double gamma = mu / (2 * m_eff);
  return M_PI / std::sqrt(k / m_eff - gamma * gamma);
}

// The contact part for particles of mass m: the wall dashpot is the pair one
// (thesis eq. 2.5 uses one mu) unless a wall restitution is given.
inline ContactParams contact_params(double k, double eps, std::optional<double> eps_wall, double m,
                                    DampingMass convention = DampingMass::reduced) {
  ContactParams c;
  c.k = k;
  c.convention = convention;
  c.mu_pair = dashpot_from_restitution(eps, convention == DampingMass::reduced ? m / 2 : m, k);
  c.eps_pair = convention == DampingMass::reduced ? eps : restitution_from_dashpot(c.mu_pair, m / 2, k);
  c.mu_wall = eps_wall ? dashpot_from_restitution(*eps_wall, m, k) : c.mu_pair;
  c.eps_wall = restitution_from_dashpot(c.mu_wall, m, k);
  c.t_contact = contact_time(c.mu_pair, m / 2, k);
  return c;
}

// Share of the step interval [t^n - dt/2, t^n + dt/2] spent in contact, for a
// gap h at t^n changing at rate dh/dt (either sign). The dashpot force jumps
// from 0 to mu v_n where contact starts and ends; charging it for the whole
// step (or none) whenever the sample happens to fall inside (outside) makes
// the restitution depend on the contact's phase relative to the time grid at
// first order in dt. Weighting the dashpot impulse by this share restores
// second order; it is 1 for every resting contact. The spring is continuous
// at h = 0 and needs no such care. Both outcomes are formed, so that vector
// lanes can run it.
inline double contact_fraction(double h, double rate, double dt) {
  const double travel = std::fabs(rate) * dt;  // gap change over the step
  const double whole = h < 0 ? 1.0 : 0.0, part = 0.5 - h / travel;
  return 2 * std::fabs(h) >= travel ? whole : part;  // whole: no boundary within the step
}

// F_n on i (sign convention above) for gap h, normal rate v_n and open share
// w: cohesion + k h (in overlap only) + w mu v_n, summed in this order (the
// kernels' rounding). cohesion is a force along n that acts at any gap, the
// vdW attraction for a pair (vdw.hpp), 0 for a wall.
inline double normal_force(double h, double vn, double share, double k, double mu, double cohesion) {
  const double spring = cohesion + k * h;  // -k delta
  return (h < 0 ? spring : cohesion) + share * mu * vn;
}

// Power the dashpot dissipates, w mu v_n^2 >= 0.
inline double dashpot_power(double vn, double share, double mu) { return share * mu * vn * vn; }

// Energy stored in the spring, k delta^2 / 2 (0 out of contact).
inline double spring_energy(double h, double k) { return h < 0 ? 0.5 * k * h * h : 0.0; }

}  // namespace granvdw
