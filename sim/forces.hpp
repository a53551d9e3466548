#pragma once
// Force kernel: linear spring-dashpot contacts, Hamaker attraction, walls and
// gravity in one pass over a full neighbour list (physics.md 2.1-2.4).
#include "granvdw/neighbor_list.hpp"
#include "granvdw/params.hpp"
#include "state.hpp"
#include "vdw.hpp"

namespace granvdw {

struct ForceField {
  double d = 0, m = 0, k = 0, mu = 0, mu_wall = 0, r_cut = 0;
  Vdw vdw;
  explicit ForceField(const Params& p)
      : d(p.d), m(p.m), k(p.k), mu(p.mu_pair), mu_wall(p.mu_wall), r_cut(p.r_cut), vdw(p) {}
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
