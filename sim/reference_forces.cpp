#include "reference_forces.hpp"

#include <cmath>

#include "granvdw/contact_law.hpp"

namespace granvdw {
namespace {

struct Velocity {
  double x, y, z;
};

// u^n of particle i.
Velocity predicted(const State& s, std::size_t i, double dt) {
  return {s.vx[i] + 0.5 * dt * s.ax[i], s.vy[i] + 0.5 * dt * s.ay[i], s.vz[i] + 0.5 * dt * s.az[i]};
}

// Pair (i, j), i < j: vdW, spring and dashpot along n = r_ij / r.
void add_pair(const ForceField& ff, const State& s, const Box& box, double dt, std::size_t i, std::size_t j,
              ReferenceForces& out) {
  double dx = s.x[j] - s.x[i], dy = s.y[j] - s.y[i];
  const double dz = s.z[j] - s.z[i];
  box.minimum_image(dx, dy);
  const double r = std::sqrt(dx * dx + dy * dy + dz * dz);
  const double h = r - ff.d;
  const double nx = dx / r, ny = dy / r, nz = dz / r;
  const Velocity ui = predicted(s, i, dt), uj = predicted(s, j, dt);
  const double vn = (uj.x - ui.x) * nx + (uj.y - ui.y) * ny + (uj.z - ui.z) * nz;
  const double share = contact_fraction(h, vn, dt);
  const double fn = normal_force(h, vn, share, ff.contact.k, ff.contact.mu_pair, ff.vdw.force(h));
  out.fx[i] += fn * nx;
  out.fy[i] += fn * ny;
  out.fz[i] += fn * nz;
  out.fx[j] -= fn * nx;
  out.fy[j] -= fn * ny;
  out.fz[j] -= fn * nz;
  out.scale[i] += std::fabs(fn);
  out.scale[j] += std::fabs(fn);
  out.p_diss[i] += dashpot_power(vn, share, ff.contact.mu_pair);
}

// Both walls on particle i: n = -z for the bottom wall, +z for the top one,
// the partner's velocity the walls' (contact_law.hpp).
void add_walls(const ForceField& ff, const State& s, const Walls& w, double dt, std::size_t i,
               ReferenceForces& out) {
  const double r = 0.5 * ff.d, uz = predicted(s, i, dt).z;
  const double gaps[2] = {(s.z[i] - w.zlo) - r, (w.zhi - s.z[i]) - r};
  const double nz[2] = {-1.0, 1.0};
  for (int side = 0; side < 2; ++side) {
    const double vn = (w.velocity - uz) * nz[side];
    const double share = contact_fraction(gaps[side], vn, dt);
    const double fz = nz[side] * normal_force(gaps[side], vn, share, ff.contact.k, ff.contact.mu_wall, 0.0);
    out.fz[i] += fz;
    out.scale[i] += std::fabs(fz);
    out.p_wall[i] += fz * w.velocity;
    out.p_diss[i] += dashpot_power(vn, share, ff.contact.mu_wall);
  }
}

}  // namespace

ReferenceForces reference_forces(const ForceField& ff, const State& s, const Walls& w, double dt) {
  const std::size_t n = s.size();
  ReferenceForces out;
  for (auto* v : {&out.fx, &out.fy, &out.fz, &out.p_diss, &out.p_wall, &out.scale}) v->assign(n, 0.0);
  const Box box{w.lx, w.ly, w.zlo, w.zhi};
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) add_pair(ff, s, box, dt, i, j, out);
    add_walls(ff, s, w, dt, i, out);
  }
  return out;
}

}  // namespace granvdw
