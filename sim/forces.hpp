#pragma once
// Force kernel: linear spring-dashpot contacts, Hamaker attraction, walls and
// gravity in one pass over a full neighbour list (physics.md 2.1-2.4).
#include <algorithm>

#include "granvdw/neighbor_list.hpp"
#include "granvdw/params.hpp"
#include "state.hpp"
#include "vdw.hpp"

namespace granvdw {

struct ForceField {
  double d = 0, m = 0, k = 0, mu = 0, mu_wall = 0;
  // Gaps below which a pair may be in contact for part of the step (see
  // contact_fraction in forces.cpp): closing speeds up to 0.01 d per step,
  // 0.7 m/s at the defaults, 70 times the drive velocity. A faster pair
  // just falls back to plain sampling.
  double near = 0;
  double r_cut = 0;  // kernel range: the vdW range, at least d + near
  Vdw vdw;
  explicit ForceField(const Params& p)
      : d(p.d), m(p.m), k(p.k), mu(p.mu_pair), mu_wall(p.mu_wall), near(0.01 * p.d),
        r_cut(std::max(p.r_cut, p.d + near)), vdw(p) {}
  ForceField() = default;
};

struct Walls {
  double zlo, zhi, velocity;
  double lx, ly;
};

// Accelerations a^n = F(r^n, u^n)/m with the dashpot velocity predicted as
// u^n = v^{n-1/2} + dt/2 a^{n-1} (physics.md 3). Also returns, per particle,
// the dashpot power (half of each pair's) and the power the walls deliver.
void compute_accelerations(const ForceField& ff, const State& s, const NeighborList& nl, const Walls& w,
                           double g, double dt, double* ax, double* ay, double* az, double* p_diss,
                           double* p_wall);

// What thermo output reports about the configuration r^n.
struct Contacts {
  double elastic = 0;   // J, pair and wall springs
  double vdw = 0;       // J
  std::int64_t pair_contacts = 0, wall_contacts = 0, bonds = 0;  // bonds: gap < h_cut
  double max_overlap = 0;  // in units of d
};
Contacts measure_contacts(const ForceField& ff, const State& s, const NeighborList& nl, const Walls& w);

}  // namespace granvdw
