#pragma once
// Quantities derived from a Config, in SI: what the force kernels use and
// what a physicist checks before trusting a run (physics.md sections 1-2).
#include <cstdint>
#include <string>

#include "granvdw/config.hpp"

namespace granvdw {

struct Params {
  double d, m, k;
  double mu_pair, mu_wall;      // dashpots, kg/s
  double eps_pair, eps_wall;    // restitution coefficients they give
  double t_contact;             // pair collision time pi/omega
  double steps_per_collision;
  VdwModel vdw;
  double hamaker, h_cut, h0, shift_c;
  double U0;                    // well depth from contact to h_cut
  double A_shift;               // shifted-force constant A_s
  double r_cut;                 // interaction range centre to centre
  double lx, ly, L;             // m
  double amplitude, omega;      // m, rad/s
  double g, ramp_time;
  double dt;
  std::int64_t n;
  double filling_fraction;
};

Params derive(const Config& c);

// Dashpot coefficient giving restitution eps for effective mass m_eff.
double dashpot_from_restitution(double eps, double m_eff, double k);
// Restitution of a dashpot mu on effective mass m_eff (inverse of the above).
double restitution_from_dashpot(double mu, double m_eff, double k);
// Collision time pi/omega of the damped oscillator.
double contact_time(double mu, double m_eff, double k);

double particle_mass(double d, double rho);
std::int64_t particles_for_filling(double phi, double d, double lx, double ly, double lz);

// Lines "name = value unit" for the start-up report.
std::string describe(const Params& p);

}  // namespace granvdw
