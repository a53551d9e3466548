#include "forces.hpp"
#include "granvdw/parallel.hpp"

#include <algorithm>
#include <cmath>

namespace granvdw {
namespace {

// Share of the step interval [t^n - dt/2, t^n + dt/2] spent in contact, for a
// gap h at t^n changing at rate dh/dt. The dashpot force jumps from 0 to
// mu v_n where contact starts and ends; charging it for the whole step (or
// none) whenever the sample happens to fall inside (outside) makes the
// restitution depend on the contact's phase relative to the time grid at
// first order in dt (0.6 % at eps = 0.6, dt = 1e-6 s). Weighting the dashpot
// impulse by this fraction restores second order. The spring is continuous
// at h = 0 and needs no such care.
inline double contact_fraction(double h, double rate, double dt) {
  const double travel = std::fabs(rate) * dt;  // gap change over the step
  if (2 * std::fabs(h) >= travel) return h < 0 ? 1.0 : 0.0;  // no boundary within the step
  return 0.5 - h / travel;
}

}  // namespace

void ForceBuffers::resize(std::size_t n, std::size_t pairs) {
  for (auto* v : {&ax, &ay, &az, &p_diss, &p_wall}) v->resize(n);
  pair_force.resize(3 * pairs);
}

void pair_and_wall_forces(const ForceField& ff, const State& s, const VerletList& vl, const Walls& w,
                          double dt, ForceBuffers& out) {
  const std::size_t n = s.size();
  const NeighborList& pairs = vl.pairs();
  out.resize(n, pairs.index.size());
  const double* x = s.x.data();
  const double* y = s.y.data();
  const double* z = s.z.data();
  const double* vx = s.vx.data();
  const double* vy = s.vy.data();
  const double* vz = s.vz.data();
  const double* px = s.ax.data();
  const double* py = s.ay.data();
  const double* pz = s.az.data();
  const double hdt = 0.5 * dt, r = 0.5 * ff.d;
  const double rc2 = ff.r_cut * ff.r_cut, d = ff.d, k = ff.k, mu = ff.mu, near = ff.near;
  const double hx = 0.5 * w.lx, hy = 0.5 * w.ly;
  const std::uint32_t* off = pairs.offset.data();
  const std::uint32_t* idx = pairs.index.data();
  double* pf = out.pair_force.data();
  double* ax = out.ax.data();
  double* ay = out.ay.data();
  double* az = out.az.data();

#pragma omp parallel for schedule(static, kChunk) if (n >= kMinParallel)
  for (std::size_t i = 0; i < n; ++i) {
    const double uxi = vx[i] + hdt * px[i], uyi = vy[i] + hdt * py[i], uzi = vz[i] + hdt * pz[i];
    double fx = 0, fy = 0, fz = 0, diss = 0;
    for (std::uint32_t q = off[i]; q < off[i + 1]; ++q) {
      const std::uint32_t j = idx[q];
      double dx = x[j] - x[i], dy = y[j] - y[i];
      const double dz = z[j] - z[i];
      dx -= dx > hx ? w.lx : (dx < -hx ? -w.lx : 0.0);
      dy -= dy > hy ? w.ly : (dy < -hy ? -w.ly : 0.0);
      const double r2 = dx * dx + dy * dy + dz * dz;
      double* f = pf + 3 * static_cast<std::size_t>(q);
      if (r2 >= rc2) {
        f[0] = f[1] = f[2] = 0;
        continue;
      }
      const double dist = std::sqrt(r2), inv = 1 / dist;
      const double nx = dx * inv, ny = dy * inv, nz = dz * inv;
      const double h = dist - d;
      double fn = ff.vdw.force(h);  // along n: towards j
      if (h < near) {
        const double vn = (vx[j] + hdt * px[j] - uxi) * nx + (vy[j] + hdt * py[j] - uyi) * ny +
                          (vz[j] + hdt * pz[j] - uzi) * nz;
        const double frac = contact_fraction(h, vn, dt);
        if (h < 0) fn += k * h;  // -k delta
        fn += frac * mu * vn;
        diss += frac * mu * vn * vn;
      }
      f[0] = fn * nx;
      f[1] = fn * ny;
      f[2] = fn * nz;
      fx += f[0];
      fy += f[1];
      fz += f[2];
    }
    // Walls: gap = distance to the wall minus d/2; the dashpot acts on the
    // particle's velocity relative to the wall, weighted as for pairs.
    double pw = 0;
    const double rel = w.velocity - uzi;
    const double gb = (z[i] - w.zlo) - r, gt = (w.zhi - z[i]) - r;
    if (gb < near) {
      const double frac = contact_fraction(gb, rel, dt);
      const double f = (gb < 0 ? -k * gb : 0.0) + frac * ff.mu_wall * rel;
      fz += f;
      pw += f * w.velocity;
      diss += frac * ff.mu_wall * rel * rel;
    }
    if (gt < near) {
      const double frac = contact_fraction(gt, rel, dt);
      const double f = (gt < 0 ? k * gt : 0.0) + frac * ff.mu_wall * rel;
      fz += f;
      pw += f * w.velocity;
      diss += frac * ff.mu_wall * rel * rel;
    }
    ax[i] = fx;
    ay[i] = fy;
    az[i] = fz;
    out.p_diss[i] = diss;
    out.p_wall[i] = pw;
  }

}

void compute_accelerations(const ForceField& ff, const State& s, const VerletList& vl, const Walls& w,
                           double g, double dt, ForceBuffers& out) {
  pair_and_wall_forces(ff, s, vl, w, dt, out);
  const std::size_t n = s.size();
  const double inv_m = 1 / ff.m;
#pragma omp parallel for schedule(static, kChunk) if (n >= kMinParallel)
  for (std::size_t j = 0; j < n; ++j) gather_acceleration(vl, j, inv_m, g, out);
}

Contacts measure_contacts(const ForceField& ff, const State& s, const VerletList& vl, const Walls& w) {
  const NeighborList& nl = vl.pairs();
  const std::size_t n = s.size();
  const double rc2 = ff.r_cut * ff.r_cut, r = 0.5 * ff.d;
  std::vector<double> el(n), vd(n), ov(n);
  std::vector<std::int64_t> pc(n), wc(n), bo(n);
#pragma omp parallel for schedule(static, kChunk) if (n >= kMinParallel)
  for (std::size_t i = 0; i < n; ++i) {
    double e = 0, v = 0, o = 0;
    std::int64_t c = 0, b = 0, cw = 0;
    for (std::uint32_t j : nl.of(i)) {
      double dx = s.x[j] - s.x[i], dy = s.y[j] - s.y[i];
      const double dz = s.z[j] - s.z[i];
      Box{w.lx, w.ly, 0, 0}.minimum_image(dx, dy);
      const double r2 = dx * dx + dy * dy + dz * dz;
      if (r2 >= rc2) continue;
      const double h = std::sqrt(r2) - ff.d;
      v += ff.vdw.energy(h);
      if (h < ff.vdw.h_cut && ff.vdw.model != VdwModel::off) ++b;
      if (h < 0) {
        e += 0.5 * ff.k * h * h;
        o = std::max(o, -h);
        ++c;
      }
    }
    for (const double db : {r - (s.z[i] - w.zlo), r - (w.zhi - s.z[i])})
      if (db > 0) {
        e += 0.5 * ff.k * db * db;
        o = std::max(o, db);
        ++cw;
      }
    el[i] = e;
    vd[i] = v;
    ov[i] = o;
    pc[i] = c;
    wc[i] = cw;
    bo[i] = b;
  }
  Contacts out;
  for (std::size_t i = 0; i < n; ++i) {
    out.elastic += el[i];
    out.vdw += vd[i];
    out.max_overlap = std::max(out.max_overlap, ov[i]);
    out.pair_contacts += pc[i];
    out.wall_contacts += wc[i];
    out.bonds += bo[i];
  }
  out.max_overlap /= ff.d;
  return out;
}

}  // namespace granvdw
