#pragma once
// Quantities derived from a Config, in SI: what the force kernels use and
// what a physicist checks before trusting a run (docs/model.md sections 1-2).
// Each model's part is derived beside its formulas: contact_law.hpp, vdw.hpp.
#include <cstdint>
#include <string>

#include "granvdw/config.hpp"
#include "granvdw/contact_law.hpp"
#include "granvdw/vdw.hpp"

namespace granvdw {

// The parameters in parts, one per model, so that a new model (friction,
// polydispersity) adds a part and the kernels that need it, instead of
// fields every kernel copies. The contact and vdW parts are derived beside
// their formulas (contact_law.hpp, vdw.hpp).
struct ParticleParams {  // monodisperse spheres
  double d = 0, m = 0;   // m, kg
};
struct SlabParams {  // periodic in x and y, walls a gap L apart along z (m)
  double lx = 0, ly = 0, L = 0;
};
struct DriveParams {  // walls at z_b = A sin(omega t), z_t = z_b + L (drive.hpp)
  double amplitude = 0, omega = 0;  // m, rad/s
};
struct GravityParams {  // -g z, ramped linearly from 0 over ramp_time
  double g = 0, ramp_time = 0;  // m/s^2, s
};
struct IntegrationParams {
  double dt = 0;                   // s
  double steps_per_collision = 0;  // t_c / dt
};
struct SystemParams {
  std::int64_t n = 0;
  double filling_fraction = 0;  // N pi d^3 / (6 lx ly L)
};

struct Params {
  ParticleParams particles;
  ContactParams contact;
  VdwParams vdw;
  double r_cut = 0;  // range of the pair force, centre to centre
  SlabParams slab;
  DriveParams drive;
  GravityParams gravity;
  IntegrationParams run;
  SystemParams system;
};

Params derive(const Config& c);

double particle_mass(double d, double rho);
std::int64_t particles_for_filling(double phi, double d, double lx, double ly, double lz);

// Lines "name = value unit" for the start-up report.
std::string describe(const Params& p);

}  // namespace granvdw
