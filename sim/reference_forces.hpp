#pragma once
// The force law of forces.hpp written the plain way, as a check on the fast
// kernels (as miniMD keeps compute_original beside its optimised force
// loops): every pair of particles, minimum image, no Verlet list, no cell
// order, no vector lanes, no thread-dependent anything. It calls the same
// law (granvdw/contact_law.hpp, granvdw/vdw.hpp) for every pair and wall at
// any gap, where the fast path skips pairs beyond r_cut and contacts beyond
// `near`, so agreement also checks those shortcuts. O(N^2): for tests.
#include <vector>

#include "forces.hpp"
#include "state.hpp"

namespace granvdw {

struct ReferenceForces {
  std::vector<double> fx, fy, fz;  // F(r^n, u^n) on each particle, N
  std::vector<double> p_diss;      // dashpot power, a pair's charged to its lower index
  std::vector<double> p_wall;      // power the walls deliver
  // Sum of the magnitudes of the force terms on each particle: the scale
  // against which rounding in the sum of the terms is judged.
  std::vector<double> scale;
};

// Forces with the dashpots' velocity u^n = v^{n-1/2} + dt/2 a^{n-1}
// (docs/model.md 3) from s.v and s.a; walls w; no gravity.
ReferenceForces reference_forces(const ForceField& ff, const State& s, const Walls& w, double dt);

}  // namespace granvdw
