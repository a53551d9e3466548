#include "forces.hpp"
#include "granvdw/parallel.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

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

// Clones for AVX-512 and AVX2 machines, picked at load time, and the portable
// baseline: without FMA contraction every clone rounds alike, so the choice
// does not change results.
#define GRANVDW_CLONES __attribute__((target_clones("avx512f", "avx2", "default")))

// What the vdW pass over slots reads, copied into locals in the kernel so
// that its stores through pf cannot be taken to change them.
struct SlotKernel {
  const double *x, *y, *z;
  const std::uint32_t *owner, *partner;
  double lx, ly, rc2, d;
  Vdw::Uniform vdw;
  double* pf;
};

// Slots [q0, q1): the vdW force of each pair within r_cut (zero beyond) and
// its gap, branch-free so that the pairs of many rows fill the vector lanes.
// Contacts are left to add_contact.
GRANVDW_CLONES void vdw_slots(const SlotKernel& k, std::size_t q0, std::size_t q1) {
  const double *__restrict x = k.x, *__restrict y = k.y, *__restrict z = k.z;
  const std::uint32_t *__restrict owner = k.owner, *__restrict partner = k.partner;
  double* __restrict pf = k.pf;
  const double lx = k.lx, ly = k.ly, hx = 0.5 * lx, hy = 0.5 * ly, rc2 = k.rc2, d = k.d;
  const Vdw::Uniform vdw = k.vdw;
  constexpr double kFar = std::numeric_limits<double>::infinity();
#pragma omp simd
  for (std::size_t q = q0; q < q1; ++q) {
    const std::uint32_t i = owner[q], j = partner[q];
    const double dx = nearest_image(x[j] - x[i], hx, lx), dy = nearest_image(y[j] - y[i], hy, ly);
    const double dz = z[j] - z[i];
    const double r2 = dx * dx + dy * dy + dz * dz;
    const bool in = r2 < rc2;
    const double dist = std::sqrt(r2), inv = 1 / dist;
    const double h = dist - d;
    const double fn = vdw.force(h);  // along n: towards j
    const double fx = fn * (dx * inv), fy = fn * (dy * inv), fz = fn * (dz * inv);
    double* f = pf + kSlotLanes * q;
    f[0] = in ? fx : 0.0;
    f[1] = in ? fy : 0.0;
    f[2] = in ? fz : 0.0;
    f[3] = in ? h : kFar;
  }
}

// The slot q of a pair with gap below ff.near: its force again, now with
// spring and dashpot (the same operations as vdw_slots, so the same n and
// h), and the dashpot's power charged to the first partner.
void add_contact(const ForceField& ff, const State& s, const VerletList& vl, const Walls& w, double dt,
                 std::size_t q, ForceBuffers& out) {
  const std::uint32_t i = vl.owner()[q], j = vl.pairs().index[q];
  const double hdt = 0.5 * dt;
  const double dx = nearest_image(s.x[j] - s.x[i], 0.5 * w.lx, w.lx), dy = nearest_image(s.y[j] - s.y[i], 0.5 * w.ly, w.ly);
  const double dz = s.z[j] - s.z[i];
  const double r2 = dx * dx + dy * dy + dz * dz;
  const double dist = std::sqrt(r2), inv = 1 / dist;
  const double nx = dx * inv, ny = dy * inv, nz = dz * inv;
  const double h = dist - ff.d;
  double fn = ff.vdw.force(h);
  const double uxi = s.vx[i] + hdt * s.ax[i], uyi = s.vy[i] + hdt * s.ay[i], uzi = s.vz[i] + hdt * s.az[i];
  const double vn = (s.vx[j] + hdt * s.ax[j] - uxi) * nx + (s.vy[j] + hdt * s.ay[j] - uyi) * ny +
                    (s.vz[j] + hdt * s.az[j] - uzi) * nz;
  const double frac = contact_fraction(h, vn, dt);
  if (h < 0) fn += ff.k * h;  // -k delta
  fn += frac * ff.mu * vn;
  out.p_diss[i] += frac * ff.mu * vn * vn;
  double* f = out.pair_force.data() + kSlotLanes * q;
  f[0] = fn * nx;
  f[1] = fn * ny;
  f[2] = fn * nz;
}

// Four doubles from memory of any alignment; on x86-64-v2 two SSE registers.
using Lanes = double __attribute__((vector_size(32), aligned(8)));
inline const Lanes& slot(const double* pf, std::size_t q) {
  return *reinterpret_cast<const Lanes*>(pf + kSlotLanes * q);  // vector types alias their elements
}

// Everything gather_range reads or writes, as raw pointers: through the
// vectors the compiler would reload each data pointer after every store.
struct GatherKernel {
  const std::uint32_t *row, *in_offset, *in_slot;
  const double *pf, *z, *vz, *pz;
  double *ax, *ay, *az, *p_diss, *p_wall;
  double zlo, zhi, r, velocity, k, mu_wall, near, hdt, dt, inv_m, g;
};

GRANVDW_CLONES void gather_range(const GatherKernel& k, std::size_t begin, std::size_t end) {
  const std::uint32_t *__restrict row = k.row, *__restrict in_offset = k.in_offset, *__restrict in_slot = k.in_slot;
  const double *__restrict pf = k.pf, *__restrict z = k.z, *__restrict vz = k.vz, *__restrict pz = k.pz;
  double *__restrict ax = k.ax, *__restrict ay = k.ay, *__restrict az = k.az;
  double *__restrict p_diss = k.p_diss, *__restrict p_wall = k.p_wall;
  const double zlo = k.zlo, zhi = k.zhi, r = k.r, velocity = k.velocity, stiff = k.k, mu_wall = k.mu_wall;
  const double near = k.near, hdt = k.hdt, dt = k.dt, inv_m = k.inv_m, g = k.g;
  for (std::size_t i = begin; i < end; ++i) {
    Lanes f = {};  // lane 3 sums gaps: unused
    for (std::uint32_t q = row[i]; q < row[i + 1]; ++q) f += slot(pf, q);
    // Walls: gap = distance to the wall minus d/2; the dashpot acts on the
    // particle's velocity relative to the wall, weighted as for pairs.
    double fz = f[2], pw = 0, diss = p_diss[i];
    const double rel = velocity - (vz[i] + hdt * pz[i]);
    const double gb = (z[i] - zlo) - r, gt = (zhi - z[i]) - r;
    if (gb < near) {
      const double frac = contact_fraction(gb, rel, dt);
      const double fw = (gb < 0 ? -stiff * gb : 0.0) + frac * mu_wall * rel;
      fz += fw;
      pw += fw * velocity;
      diss += frac * mu_wall * rel * rel;
    }
    if (gt < near) {
      const double frac = contact_fraction(gt, rel, dt);
      const double fw = (gt < 0 ? stiff * gt : 0.0) + frac * mu_wall * rel;
      fz += fw;
      pw += fw * velocity;
      diss += frac * mu_wall * rel * rel;
    }
    f[2] = fz;
    for (std::uint32_t m = in_offset[i]; m < in_offset[i + 1]; ++m) f -= slot(pf, in_slot[m]);
    ax[i] = f[0] * inv_m;
    ay[i] = f[1] * inv_m;
    az[i] = f[2] * inv_m - g;
    p_diss[i] = diss;
    p_wall[i] = pw;
  }
}

}  // namespace

void ForceBuffers::resize(std::size_t n, std::size_t pairs) {
  for (auto* v : {&ax, &ay, &az, &p_diss, &p_wall}) v->resize(n);
  pair_force.resize(kSlotLanes * pairs);
}

void pair_forces(const ForceField& ff, const State& s, const VerletList& vl, const Walls& w, double dt,
                 ForceBuffers& out) {
  const std::size_t n = s.size();
  const NeighborList& pairs = vl.pairs();
  out.resize(n, pairs.index.size());
  const SlotKernel kernel{s.x.data(), s.y.data(), s.z.data(), vl.owner().data(), pairs.index.data(),
                          w.lx,       w.ly,       ff.r_cut * ff.r_cut, ff.d, ff.vdw.uniform(), out.pair_force.data()};
  const std::uint32_t* off = pairs.offset.data();
  const double* pf = out.pair_force.data();
  const std::size_t chunks = (n + kChunk - 1) / kChunk;
  // Chunks of kChunk particles and their rows' slots: a first partner's
  // slots, and so its dashpot power, stay with one thread.
#pragma omp parallel for schedule(static, 1) if (n >= kMinParallel)
  for (std::size_t c = 0; c < chunks; ++c) {
    const std::size_t begin = c * kChunk, end = std::min(n, begin + kChunk);
    std::fill(out.p_diss.begin() + begin, out.p_diss.begin() + end, 0.0);
    vdw_slots(kernel, off[begin], off[end]);
    for (std::size_t q = off[begin]; q < off[end]; ++q)
      if (pf[kSlotLanes * q + 3] < ff.near) add_contact(ff, s, vl, w, dt, q, out);
  }
}

void gather_forces(const ForceField& ff, const State& s, const VerletList& vl, const Walls& w, double g,
                   double dt, std::size_t begin, std::size_t end, ForceBuffers& out) {
  const GatherKernel kernel{vl.pairs().offset.data(), vl.incoming().offset.data(), vl.incoming().index.data(),
                            out.pair_force.data(), s.z.data(), s.vz.data(), s.az.data(), out.ax.data(),
                            out.ay.data(), out.az.data(), out.p_diss.data(), out.p_wall.data(), w.zlo, w.zhi,
                            0.5 * ff.d, w.velocity, ff.k, ff.mu_wall, ff.near, 0.5 * dt, dt, 1 / ff.m, g};
  gather_range(kernel, begin, end);
}

void compute_accelerations(const ForceField& ff, const State& s, const VerletList& vl, const Walls& w,
                           double g, double dt, ForceBuffers& out) {
  pair_forces(ff, s, vl, w, dt, out);
  const std::size_t n = s.size();
  const std::size_t chunks = (n + kChunk - 1) / kChunk;
#pragma omp parallel for schedule(static, 1) if (n >= kMinParallel)
  for (std::size_t c = 0; c < chunks; ++c)
    gather_forces(ff, s, vl, w, g, dt, c * kChunk, std::min(n, (c + 1) * kChunk), out);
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
