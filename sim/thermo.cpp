#include "thermo.hpp"

namespace granvdw {

Thermo assemble_thermo(const State& s, const ForceBuffers& f, const Contacts& c, const ThermoStep& at,
                       std::array<std::vector<double>, 3>& v) {
  const std::size_t n = s.size();
  const double dt = at.dt;
  for (auto& axis : v) axis.resize(n);
  double ke = 0, diss = 0, work = 0, zsum = 0;
  for (std::size_t i = 0; i < n; ++i) {
    v[0][i] = s.vx[i] + 0.5 * dt * f.ax[i];
    v[1][i] = s.vy[i] + 0.5 * dt * f.ay[i];
    v[2][i] = s.vz[i] + 0.5 * dt * f.az[i];
    ke += v[0][i] * v[0][i] + v[1][i] * v[1][i] + v[2][i] * v[2][i];
    // Step n's power acts over [t^{n-1/2}, t^{n+1/2}]: half of it is in E^n.
    diss += s.dissipated[i] + 0.5 * dt * f.p_diss[i];
    work += s.wall_work[i] + 0.5 * dt * f.p_wall[i];
    zsum += s.z[i];
  }
  Thermo t;
  t.step = at.step;
  t.time = at.time;
  t.kinetic = 0.5 * at.m * ke;
  t.elastic = c.elastic;
  t.vdw = c.vdw;
  t.gravity = at.m * at.g * zsum;
  t.total = t.kinetic + c.elastic + c.vdw + t.gravity;
  t.dissipated = diss;
  t.wall_work = work;
  t.pair_contacts = c.pair_contacts;
  t.wall_contacts = c.wall_contacts;
  t.bonds = c.bonds;
  t.max_overlap = c.max_overlap;
  t.zlo = at.walls.zlo;
  t.zhi = at.walls.zhi;
  return t;
}

}  // namespace granvdw
