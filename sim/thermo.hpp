#pragma once
// Thermo output of a measured step n, assembled from the force kernel's
// outputs apart from the step itself (as miniMD keeps thermo.cpp apart from
// integrate.cpp). Energies use the full-step velocity
// v^n = (v^{n-1/2} + v^{n+1/2})/2 = v^{n-1/2} + (dt/2) a^n (docs/model.md 3).
#include <array>
#include <cstdint>
#include <vector>

#include "forces.hpp"
#include "state.hpp"

namespace granvdw {

// Observables of step n.
struct Thermo {
  std::int64_t step = 0;
  double time = 0;
  double kinetic = 0, elastic = 0, vdw = 0, gravity = 0, total = 0;
  double wall_work = 0, dissipated = 0;  // cumulative since step 0
  std::int64_t pair_contacts = 0, wall_contacts = 0, bonds = 0;
  double max_overlap = 0;  // d
  double zlo = 0, zhi = 0;
};

// Where and when step n is, beside the state and the forces.
struct ThermoStep {
  std::int64_t step = 0;
  double time = 0, dt = 0;
  double m = 0, g = 0;  // particle mass, gravity at t^n
  Walls walls;
};

// Step n's observables from the state (r^n, v^{n-1/2}, accumulated powers),
// a^n and the powers of step n (f), and the configuration's energies and
// counts (c). Writes v^n of every particle into v, in the state's order.
Thermo assemble_thermo(const State& s, const ForceBuffers& f, const Contacts& c, const ThermoStep& at,
                       std::array<std::vector<double>, 3>& v);

}  // namespace granvdw
