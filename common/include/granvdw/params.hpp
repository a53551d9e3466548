#pragma once
// Quantities derived from a Config, in SI: what the force kernels use and
// what a physicist checks before trusting a run (physics.md sections 1-2).
// Each model's part is derived beside its formulas: contact_law.hpp, vdw.hpp.
#include <cstdint>
#include <string>

#include "granvdw/config.hpp"
#include "granvdw/contact_law.hpp"
#include "granvdw/vdw.hpp"

namespace granvdw {

struct Params {
  double d, m;
  ContactParams contact;
  double steps_per_collision;
  VdwParams vdw;
  double r_cut;                 // interaction range centre to centre
  double lx, ly, L;             // m
  double amplitude, omega;      // m, rad/s
  double g, ramp_time;
  double dt;
  std::int64_t n;
  double filling_fraction;
};

Params derive(const Config& c);

double particle_mass(double d, double rho);
std::int64_t particles_for_filling(double phi, double d, double lx, double ly, double lz);

// Lines "name = value unit" for the start-up report.
std::string describe(const Params& p);

}  // namespace granvdw
