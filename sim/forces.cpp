#include "forces.hpp"
#include "granvdw/parallel.hpp"

#include <omp.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <span>

namespace granvdw {
namespace {

// A spinning wait's pause: lets the other hyperthread run, saves power.
inline void spin_pause() {
#if defined(__x86_64__) || defined(__i386__)
  __builtin_ia32_pause();
#endif
}

// Clones for AVX-512 and AVX2 machines, picked at load time, and the portable
// baseline: without FMA contraction every clone rounds alike, so the choice
// does not change results. A test build may compile this file with one of
// them only (GRANVDW_CLONE_AVX512F, _AVX2, _BASELINE; tests/sim) to check
// each against the reference kernel, as the load-time choice cannot be forced.
#if defined(GRANVDW_CLONE_AVX512F)
#define GRANVDW_CLONES __attribute__((target("avx512f")))
#elif defined(GRANVDW_CLONE_AVX2)
#define GRANVDW_CLONES __attribute__((target("avx2")))
#elif defined(GRANVDW_CLONE_BASELINE)
#define GRANVDW_CLONES
#elif defined(__clang__)
// clang (clang-tidy's parser) has no target_clones on templates; GCC builds
// the clones, clang-tidy checks the code.
#define GRANVDW_CLONES
#else
#define GRANVDW_CLONES __attribute__((target_clones("avx512f", "avx2", "default")))
#endif

// What the vdW pass over slots reads, copied into locals in the kernel so
// that its stores through action cannot be taken to change them.
struct SlotKernel {
  const double *x, *y, *z;
  const std::uint32_t *owner, *partner;
  double lx, ly, rc2, d;
  Vdw::Uniform vdw;
  double* action;  // force terms q
};

// Slots [q0, q1): the vdW force of each pair within r_cut (zero beyond) on
// its first partner, and its gap, branch-free so that the pairs of many rows
// fill the vector lanes. Contacts are left to contact_slots.
GRANVDW_CLONES void vdw_slots(const SlotKernel& k, std::size_t q0, std::size_t q1) {
  const double *__restrict x = k.x, *__restrict y = k.y, *__restrict z = k.z;
  const std::uint32_t *__restrict owner = k.owner, *__restrict partner = k.partner;
  double* __restrict action = k.action;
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
    const double fx = in ? fn * (dx * inv) : 0.0, fy = in ? fn * (dy * inv) : 0.0;
    const double fz = in ? fn * (dz * inv) : 0.0;
    double* a = action + kTermLanes * q;
    a[0] = fx;
    a[1] = fy;
    a[2] = fz;
    a[3] = in ? h : kFar;
  }
}

// The slots among `candidates` whose gap is below near, and their partners:
// an index list the vector loop of contact_slots can gather through (GCC
// does not vectorise a gather through a gathered index). Returns their
// number. Branch-free: which candidates are near is as good as random.
struct NearList {
  std::uint32_t *slot, *first, *second;
};
std::size_t near_slots(const double* __restrict action, const std::uint32_t* __restrict owner,
                       const std::uint32_t* __restrict partner, double near,
                       std::span<const std::uint32_t> candidates, const NearList& list) {
  std::uint32_t* __restrict slot = list.slot;
  std::size_t m = 0;
  for (const std::uint32_t q : candidates) {
    slot[m] = q;
    m += action[kTermLanes * q + 3] < near;
  }
  for (std::size_t e = 0; e < m; ++e) {
    list.first[e] = owner[slot[e]];
    list.second[e] = partner[slot[e]];
  }
  return m;
}

// What contact_slots reads.
struct ContactKernel {
  const double *x, *y, *z, *ux, *uy, *uz;  // u: u^n, the dashpots' velocity
  double lx, ly, d, k, mu, dt;
  Vdw::Uniform vdw;
};

// The listed pairs near contact: their force on the first partner again,
// now with spring and dashpot (the same operations as vdw_slots, so the same
// n and h), and the dashpot's power, into out[0..3][e]. A vector loop
// cannot store into the slots themselves (no scatter before AVX-512).
GRANVDW_CLONES void contact_slots(const ContactKernel& k, const NearList& list, std::size_t m,
                                  double* const* out) {
  const std::uint32_t *__restrict first = list.first, *__restrict second = list.second;
  const double *__restrict x = k.x, *__restrict y = k.y, *__restrict z = k.z;
  const double *__restrict ux = k.ux, *__restrict uy = k.uy, *__restrict uz = k.uz;
  double *__restrict fx = out[0], *__restrict fy = out[1], *__restrict fz = out[2], *__restrict power = out[3];
  const double lx = k.lx, ly = k.ly, hx = 0.5 * lx, hy = 0.5 * ly, d = k.d, stiff = k.k, mu = k.mu;
  const double dt = k.dt;
  const Vdw::Uniform vdw = k.vdw;
#pragma omp simd
  for (std::size_t e = 0; e < m; ++e) {
    const std::uint32_t i = first[e], j = second[e];
    const double dx = nearest_image(x[j] - x[i], hx, lx), dy = nearest_image(y[j] - y[i], hy, ly);
    const double dz = z[j] - z[i];
    const double r2 = dx * dx + dy * dy + dz * dz;
    const double dist = std::sqrt(r2), inv = 1 / dist;
    const double nx = dx * inv, ny = dy * inv, nz = dz * inv;
    const double h = dist - d;
    const double vn = (ux[j] - ux[i]) * nx + (uy[j] - uy[i]) * ny + (uz[j] - uz[i]) * nz;
    const double frac = contact_fraction(h, vn, dt);
    const double fn = normal_force(h, vn, frac, stiff, mu, vdw.force(h));
    fx[e] = fn * nx;
    fy[e] = fn * ny;
    fz[e] = fn * nz;
    power[e] = dashpot_power(vn, frac, mu);
  }
}

// Slots [q0, q1) of a dense chunk, where most slots are near contact (a
// plug): the force on the first partner of every pair with spring and
// dashpot where it is near, in one pass instead of vdw_slots, near_slots
// and contact_slots, and the dashpot power into power[q - q0]. The same
// operations as in those kernels, selected lane by lane, so the forces and
// powers are theirs bit for bit: near = within r_cut and h < near (what
// near_slots finds from vdw_slots's gaps), the vdW force alone elsewhere
// within r_cut, zero beyond; the power is +0 where not near. Slot q's term
// goes to s.action[q - q0], like its power.
GRANVDW_CLONES void dense_slots(const SlotKernel& s, const ContactKernel& k, double near_gap, double* power,
                                std::size_t q0, std::size_t q1) {
  const double *__restrict x = k.x, *__restrict y = k.y, *__restrict z = k.z;
  const double *__restrict ux = k.ux, *__restrict uy = k.uy, *__restrict uz = k.uz;
  const std::uint32_t *__restrict owner = s.owner, *__restrict partner = s.partner;
  double *__restrict action = s.action, *__restrict pw = power;
  const double lx = k.lx, ly = k.ly, hx = 0.5 * lx, hy = 0.5 * ly, d = k.d, stiff = k.k, mu = k.mu;
  const double dt = k.dt, rc2 = s.rc2, near = near_gap;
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
    const double nx = dx * inv, ny = dy * inv, nz = dz * inv;
    const double h = dist - d;
    const bool touch = in && h < near;
    const double vn = (ux[j] - ux[i]) * nx + (uy[j] - uy[i]) * ny + (uz[j] - uz[i]) * nz;
    const double frac = contact_fraction(h, vn, dt);
    const double attract = vdw.force(h), fn = touch ? normal_force(h, vn, frac, stiff, mu, attract) : attract;
    double* a = action + kTermLanes * (q - q0);
    a[0] = in ? fn * nx : 0.0;
    a[1] = in ? fn * ny : 0.0;
    a[2] = in ? fn * nz : 0.0;
    a[3] = in ? h : kFar;
    pw[q - q0] = touch ? dashpot_power(vn, frac, mu) : 0.0;
  }
}

// What wall_terms reads and writes.
struct WallKernel {
  const double *z, *vz, *pz;
  double *term, *p_diss, *p_wall;  // term: the wall terms P + i
  double zlo, zhi, r, velocity, k, mu_wall, near, hdt, dt;
};

// Walls on particle i, near one: its force term and powers. Gap = distance
// to the wall minus d/2; the dashpot acts on the particle's velocity
// relative to the wall, weighted as for pairs. The law's n points to the
// wall: -z for the bottom one (so F_z = -F_n, v_n = -rel), +z for the top.
void wall_contact(const WallKernel& k, std::size_t i, double gb, double gt) {
  double fz = 0, pw = 0, diss = k.p_diss[i];
  const double rel = k.velocity - (k.vz[i] + k.hdt * k.pz[i]);  // dz_top/dt, -dz_bottom/dt
  if (gb < k.near) {
    const double frac = contact_fraction(gb, rel, k.dt);
    const double f = -normal_force(gb, -rel, frac, k.k, k.mu_wall, 0.0);
    fz += f;
    pw += f * k.velocity;
    diss += dashpot_power(-rel, frac, k.mu_wall);
  }
  if (gt < k.near) {
    const double frac = contact_fraction(gt, rel, k.dt);
    const double f = normal_force(gt, rel, frac, k.k, k.mu_wall, 0.0);
    fz += f;
    pw += f * k.velocity;
    diss += dashpot_power(rel, frac, k.mu_wall);
  }
  k.term[kTermLanes * i + 2] = fz;
  k.p_diss[i] = diss;
  k.p_wall[i] = pw;
}

// Wall terms of the listed particles (those whose rows hold one): zero but
// for the few near a wall, a branch rarely taken.
void wall_terms(const WallKernel& k, std::span<const std::uint32_t> rows) {
  for (const std::uint32_t i : rows) {
    std::fill_n(k.term + kTermLanes * i, kTermLanes, 0.0);
    const double gb = (k.z[i] - k.zlo) - k.r, gt = (k.zhi - k.z[i]) - k.r;
    if (gb < k.near || gt < k.near) wall_contact(k, i, gb, gt);
  }
}

// Four doubles from memory of any alignment; on x86-64-v2 two SSE registers.
using Lanes = double __attribute__((vector_size(32), aligned(8)));
using Bits = std::int64_t __attribute__((vector_size(32), aligned(8)));

// What running_sums reads and writes.
struct SumKernel {
  const std::uint32_t *index, *row;
  const double* term;
  double* sums;
};

// sums[row] = the sum of the row's terms up to e, in row order: after the
// row's last term, its force. Masks from the entry's flags restart the sum
// at a row's first term and negate a reaction (exactly: the sign bit), so no
// branch depends on a row's length. Lane 3 (gaps) is not used.
inline void add_term(const SumKernel& k, Lanes& acc, std::size_t e) {
  const std::uint32_t entry = k.index[e];
  const Bits t = *reinterpret_cast<const Bits*>(k.term + kTermLanes * (entry & VerletList::kTermBits));
  const std::int64_t carry = static_cast<std::int64_t>(entry >> 31) - 1;  // kRowStart: 0, else all ones
  const std::int64_t sign = static_cast<std::int64_t>(entry & VerletList::kNegate) << 33;  // bit 30 -> 63
  acc = reinterpret_cast<Lanes>(reinterpret_cast<Bits>(acc) & carry) + reinterpret_cast<Lanes>(t ^ sign);
  *reinterpret_cast<Lanes*>(k.sums + kTermLanes * k.row[e]) = acc;  // vector types alias their elements
}

// Running sums over kStreams ranges of whole rows [from[s], to[s]), advanced
// in step: each sum is a chain of dependent adds, and a second chain keeps
// the adder busy (more streams ran slower: register spills).
inline constexpr std::size_t kStreams = 2;
GRANVDW_CLONES void running_sums(const SumKernel& k, const std::size_t* from, const std::size_t* to) {
  Lanes acc[kStreams] = {};
  std::size_t common = to[0] - from[0];
  for (std::size_t s = 1; s < kStreams; ++s) common = std::min(common, to[s] - from[s]);
  for (std::size_t e = 0; e < common; ++e)
    for (std::size_t s = 0; s < kStreams; ++s) add_term(k, acc[s], from[s] + e);
  for (std::size_t s = 0; s < kStreams; ++s)
    for (std::size_t e = from[s] + common; e < to[s]; ++e) add_term(k, acc[s], e);
}

// The rows [begin, end) one at a time, each in a loop over its terms: the
// adds of running_sums in the same order from +0 (so the same sums, bit for
// bit), with one store per row instead of one per term. For rows of many
// terms (a plug), where the loop's exit is predictable.
GRANVDW_CLONES void row_sums(const SumKernel& k, const std::uint32_t* offset, std::size_t begin, std::size_t end) {
  for (std::size_t i = begin; i < end; ++i) {
    Lanes acc = {};
    for (std::uint32_t e = offset[i]; e < offset[i + 1]; ++e) {
      const std::uint32_t entry = k.index[e];
      const Bits t = *reinterpret_cast<const Bits*>(k.term + kTermLanes * (entry & VerletList::kTermBits));
      const std::int64_t sign = static_cast<std::int64_t>(entry & VerletList::kNegate) << 33;  // bit 30 -> 63
      acc = acc + reinterpret_cast<Lanes>(t ^ sign);
    }
    *reinterpret_cast<Lanes*>(k.sums + kTermLanes * i) = acc;
  }
}
// a^n of particles [begin, end) from their forces (as the move forms them).
void accelerations(const double* __restrict sums, double inv_m, double g, double* __restrict ax,
                   double* __restrict ay, double* __restrict az, std::size_t begin, std::size_t end) {
#pragma omp simd
  for (std::size_t i = begin; i < end; ++i) {
    const double* f = sums + kTermLanes * i;
    ax[i] = f[0] * inv_m;
    ay[i] = f[1] * inv_m;
    az[i] = f[2] * inv_m - g;
  }
}

}  // namespace

void ForceBuffers::resize(std::size_t n, std::size_t pairs) {
  resize_sweep(n);
  terms.resize(kTermLanes * (pairs + n));
  for (auto* v : {&near_slot, &near_first, &near_second}) v->resize(pairs);
  for (auto* v : {&near_fx, &near_fy, &near_fz, &near_power}) v->resize(pairs);
}

void ForceBuffers::resize_sweep(std::size_t n) {
  for (auto* v : {&ax, &ay, &az, &p_diss, &p_wall, &ux, &uy, &uz}) v->resize(n);
  if (terms.size() < kTermLanes * n) terms.resize(kTermLanes * n);
  sums.resize(kTermLanes * n);
}

namespace {

SlotKernel slot_kernel(const ForceField& ff, const State& s, const VerletList& vl, const Walls& w, double* action) {
  return {s.x.data(),
          s.y.data(),
          s.z.data(),
          vl.owner().data(),
          vl.pairs().index.data(),
          w.lx,
          w.ly,
          ff.r_cut * ff.r_cut,
          ff.d,
          ff.vdw.uniform(),
          action};
}

ContactKernel contact_kernel(const ForceField& ff, const State& s, const Walls& w, double dt, const ForceBuffers& out) {
  return {s.x.data(),   s.y.data(),         s.z.data(), out.ux.data(),   out.uy.data(), out.uz.data(), w.lx, w.ly, ff.d,
          ff.contact.k, ff.contact.mu_pair, dt,         ff.vdw.uniform()};
}

// `term`: where the wall terms of particles 0, 1, ... go.
WallKernel wall_kernel(const ForceField& ff, const State& s, const Walls& w, double dt, double* term,
                       ForceBuffers& out) {
  return {s.z.data(), s.vz.data(), s.az.data(), term,       out.p_diss.data(), out.p_wall.data(),
          w.zlo,      w.zhi,       0.5 * ff.d,  w.velocity, ff.contact.k,      ff.contact.mu_wall,
          ff.near,    0.5 * dt,    dt};
}

// The list's rows that hold a wall term, within [begin, end).
std::span<const std::uint32_t> wall_rows(const VerletList& vl, std::size_t begin, std::size_t end) {
  const std::vector<std::uint32_t>& reached = vl.wall_rows();
  const auto first = std::lower_bound(reached.begin(), reached.end(), begin);
  return {first, std::lower_bound(first, reached.end(), end)};
}

// u^n from the state, after a rebuild (the particles reordered) or at the
// start; otherwise the move has formed it.
void predict_velocities(const State& s, double dt, ForceBuffers& out) {
  if (out.predicted) return;
  const std::size_t n = s.size();
  const double hdt = 0.5 * dt;
#pragma omp parallel for schedule(static) if (n >= kMinParallel)
  for (std::size_t i = 0; i < n; ++i) {
    out.ux[i] = s.vx[i] + hdt * s.ax[i];
    out.uy[i] = s.vy[i] + hdt * s.ay[i];
    out.uz[i] = s.vz[i] + hdt * s.az[i];
  }
  out.predicted = true;
}

}  // namespace

void pair_forces(const ForceField& ff, const State& s, const VerletList& vl, const Walls& w, double dt,
                 ForceBuffers& out) {
  const std::size_t n = s.size();
  const NeighborList& pairs = vl.pairs();
  const std::size_t slots = pairs.index.size();
  out.resize(n, slots);
  out.sweep.cleared = false;  // gather_forces writes the sums
  double* action = out.terms.data();
  const SlotKernel kernel = slot_kernel(ff, s, vl, w, action);
  predict_velocities(s, dt, out);
  const ContactKernel contacts = contact_kernel(ff, s, w, dt, out);
  const std::uint32_t* off = pairs.offset.data();
  const std::uint32_t* owner = vl.owner().data();
  const NeighborList& touching = vl.touching();
  // Chunks of particles and their rows' slots: a first partner's
  // slots, and so its dashpot power, stay with one thread. A chunk's list
  // of near slots goes where its slots are in the scratch buffers.
  out.pair_ranges.run(n, [&](std::size_t begin, std::size_t end) {
    const auto touch = static_cast<double>(touching.offset[end] - touching.offset[begin]);
    if (touch >= out.dense_share * static_cast<double>(off[end] - off[begin])) {
      double* power = out.near_power.data() + off[begin];
      SlotKernel chunk = kernel;
      chunk.action = action + kTermLanes * off[begin];
      dense_slots(chunk, contacts, ff.near, power, off[begin], off[end]);
      // Each row's powers in slot order from 0, as the sparse path adds its
      // near slots: the others add +0.
      for (std::size_t i = begin; i < end; ++i) {
        double sum = 0;
        for (std::uint32_t q = off[i]; q < off[i + 1]; ++q) sum += power[q - off[begin]];
        out.p_diss[i] = sum;
      }
      return false;
    }
    vdw_slots(kernel, off[begin], off[end]);
    const NearList list{out.near_slot.data() + off[begin], out.near_first.data() + off[begin],
                        out.near_second.data() + off[begin]};
    double* const result[4] = {out.near_fx.data() + off[begin], out.near_fy.data() + off[begin],
                               out.near_fz.data() + off[begin], out.near_power.data() + off[begin]};
    const std::size_t m = near_slots(action, owner, pairs.index.data(), ff.near,
                                     {touching.index.data() + touching.offset[begin],
                                      touching.index.data() + touching.offset[end]},
                                     list);
    contact_slots(contacts, list, m, result);
    std::fill(out.p_diss.begin() + begin, out.p_diss.begin() + end, 0.0);
    for (std::size_t e = 0; e < m; ++e) {
      double* a = action + kTermLanes * list.slot[e];
      for (std::size_t axis = 0; axis < 3; ++axis) a[axis] = result[axis][e];
      out.p_diss[list.first[e]] += result[3][e];
    }
    return false;
  });
}

void gather_forces(const ForceField& ff, const State& s, const VerletList& vl, const Walls& w, double dt,
                   std::size_t begin, std::size_t end, ForceBuffers& out) {
  const NeighborList& terms = vl.terms();
  double* term = out.terms.data();
  std::fill(out.p_wall.begin() + begin, out.p_wall.begin() + end, 0.0);
  wall_terms(wall_kernel(ff, s, w, dt, out.terms.data() + kTermLanes * vl.pairs().index.size(), out),
             wall_rows(vl, begin, end));
  const SumKernel sums{terms.index.data(), vl.term_row().data(), term, out.sums.data()};
  if (static_cast<double>(terms.offset[end] - terms.offset[begin]) >=
      out.row_sum_terms * static_cast<double>(end - begin)) {
    row_sums(sums, terms.offset.data(), begin, end);
    return;
  }
  std::size_t from[kStreams], to[kStreams];
  for (std::size_t k = 0; k < kStreams; ++k) {
    from[k] = terms.offset[begin + (end - begin) * k / kStreams];
    to[k] = terms.offset[begin + (end - begin) * (k + 1) / kStreams];
  }
  running_sums(sums, from, to);
}

void compute_accelerations(const ForceField& ff, const State& s, const VerletList& vl, const Walls& w, double g,
                           double dt, ForceBuffers& out) {
  const std::size_t n = s.size();
  if (vl.sweeps()) {  // the sweep's order of additions, as the unmeasured steps
    const std::size_t parts = sweep_parts(n);
    prepare_sweep(s, vl, dt, parts, out);
    run_sweep_parts(
        parts, [&](std::size_t t) { return sweep_forces(ff, s, vl, w, dt, t, SweepMove{}, out); },
        [&](std::size_t t) {
          accelerations(out.sums.data(), 1 / ff.m, g, out.ax.data(), out.ay.data(), out.az.data(), out.sweep.cut[t],
                        out.sweep.cut[t + 1]);
          return false;
        });
    out.sweep.cleared = false;
    return;
  }
  pair_forces(ff, s, vl, w, dt, out);
  out.gather_ranges.run(n, [&](std::size_t begin, std::size_t end) {
    gather_forces(ff, s, vl, w, dt, begin, end, out);
    accelerations(out.sums.data(), 1 / ff.m, g, out.ax.data(), out.ay.data(), out.az.data(), begin, end);
    return false;
  });
}

namespace {

// What a thread's part of the sweep reads and writes: rows' slots go through
// dense_slots into the scratch (force and power of up to `capacity` slots),
// and from there into the force sums of the thread's particles.
struct SweepKernel {
  SlotKernel slots;  // action: the scratch's forces
  ContactKernel contacts;
  double near;
  const std::uint32_t *off, *partner;
  double *sums, *p_diss, *power;
  std::size_t capacity;
  std::size_t n;  // particles
};

Lanes& lanes(double* p) { return *reinterpret_cast<Lanes*>(p); }  // vector types alias their elements

// Own rows [i0, i1), whose slots are in the scratch: each slot's force adds
// to its row's sum and is taken from its partner's, if the thread owns that
// (j < hi, always so for the last range: kAll); the row's dashpot power from
// 0 in slot order, as pair_forces.
template <bool kAll>
GRANVDW_CLONES void scatter_rows(const SweepKernel& k, std::size_t i0, std::size_t i1, std::size_t hi) {
  const std::uint32_t q0 = k.off[i0];
  const std::uint32_t* __restrict off = k.off, * __restrict partner = k.partner;
  const double* __restrict force = k.slots.action, * __restrict pw = k.power;
  double* __restrict sums = k.sums, * __restrict p_diss = k.p_diss;
  for (std::size_t i = i0; i < i1; ++i) {
    Lanes sum = lanes(sums + kTermLanes * i);
    double power = 0;
    for (std::uint32_t q = off[i]; q < off[i + 1]; ++q) {
      const Lanes f = *reinterpret_cast<const Lanes*>(force + kTermLanes * (q - q0));
      sum = sum + f;
      power += pw[q - q0];
      const std::uint32_t j = partner[q];
      if (kAll || j < hi) lanes(sums + kTermLanes * j) -= f;
    }
    lanes(sums + kTermLanes * i) = sum;
    p_diss[i] = power;
  }
}

// Halo rows [i0, i1) (another thread's): only their reactions onto the
// thread's particles [lo, hi).
GRANVDW_CLONES void scatter_halo(const SweepKernel& k, std::size_t i0, std::size_t i1, std::size_t lo, std::size_t hi) {
  const std::uint32_t q0 = k.off[i0];
  double* force = k.slots.action;
  for (std::uint32_t q = q0; q < k.off[i1]; ++q) {
    const std::uint32_t j = k.partner[q];
    if (j >= lo && j < hi) lanes(k.sums + kTermLanes * j) -= lanes(force + kTermLanes * (q - q0));
  }
}

// Sums and wall powers of particles [a, b) back to zero, for the next sweep.
void clear_moved(double* sums, double* p_wall, std::size_t a, std::size_t b) {
  std::fill(sums + kTermLanes * a, sums + kTermLanes * b, 0.0);
  std::fill(p_wall + a, p_wall + b, 0.0);
}

// Moves particles [a, b), then clears what the move read of them while it
// is in cache (SweepPlan::cleared).
bool move_and_clear(const SweepMove& move, double* sums, double* p_wall, std::size_t a, std::size_t b) {
  const bool stale = move(a, b);
  clear_moved(sums, p_wall, a, b);
  return stale;
}

// The last row of the block from i0 that fits the scratch (at least one row).
std::size_t block_end(const SweepKernel& k, std::size_t i0, std::size_t end) {
  std::size_t i1 = i0 + 1;
  while (i1 < end && k.off[i1 + 1] - k.off[i0] <= k.capacity) ++i1;
  return i1;
}

// Halo rows [begin, end), in ascending blocks that fill the scratch.
void sweep_halo(const SweepKernel& k, std::size_t begin, std::size_t end, std::size_t lo, std::size_t hi) {
  for (std::size_t i0 = begin; i0 < end;) {
    const std::size_t i1 = block_end(k, i0, end);
    dense_slots(k.slots, k.contacts, k.near, k.power, k.off[i0], k.off[i1]);
    scatter_halo(k, i0, i1, lo, hi);
    i0 = i1;
  }
}

// The thread's own rows [lo, hi) in ascending blocks. After a block its rows'
// sums lack only their walls (reactions come from lower rows), which follow;
// then the block's particles within `inner` move (no later row and no other
// thread reads them). Returns whether a moved particle left its list reach.
bool sweep_own(const SweepKernel& k, const WallKernel& walls, std::span<const std::uint32_t> wall_list, std::size_t lo,
               std::size_t hi, SweepPlan::Run inner, const SweepMove& move) {
  bool stale = false;
  const std::uint32_t* wall = wall_list.data();
  const std::uint32_t* const walls_end = wall + wall_list.size();
  const std::size_t n = k.n;
  for (std::size_t i0 = lo; i0 < hi;) {
    const std::size_t i1 = block_end(k, i0, hi);
    dense_slots(k.slots, k.contacts, k.near, k.power, k.off[i0], k.off[i1]);
    if (hi == n)
      scatter_rows<true>(k, i0, i1, hi);
    else
      scatter_rows<false>(k, i0, i1, hi);
    const std::uint32_t* const first = wall;
    while (wall != walls_end && *wall < i1) ++wall;
    wall_terms(walls, {first, wall});
    for (const std::uint32_t* i = first; i != wall; ++i)
      lanes(k.sums + kTermLanes * *i) += lanes(walls.term + kTermLanes * *i);
    const std::size_t a = std::max<std::size_t>(i0, inner.begin), b = std::min<std::size_t>(i1, inner.end);
    if (a < b && move.run != nullptr) stale = move_and_clear(move, k.sums, walls.p_wall, a, b) || stale;
    i0 = i1;
  }
  return stale;
}

// Rows closer than this in index join one halo run (computing a row
// without reactions for the thread costs less than a short vector loop).
inline constexpr std::size_t kHaloGap = 8;

// Thread t's halo: the runs of rows below its range with a partner in it.
void plan_halo(const NeighborList& pairs, std::size_t lo, std::size_t hi, std::vector<SweepPlan::Run>& halo) {
  halo.clear();
  for (std::size_t i = 0; i < lo; ++i) {
    bool reaches = false;
    for (std::uint32_t q = pairs.offset[i]; q < pairs.offset[i + 1]; ++q)
      reaches = reaches || (pairs.index[q] >= lo && pairs.index[q] < hi);
    if (!reaches) continue;
    const auto row = static_cast<std::uint32_t>(i);
    if (!halo.empty() && row <= halo.back().end + kHaloGap)
      halo.back().end = row + 1;
    else
      halo.push_back({row, row + 1});
  }
}

// Marks the particles whose positions or u another thread reads in its
// sweep: those of its halo rows and their partners, and the partners of its
// own rows beyond its range.
std::vector<std::uint8_t> shared_particles(const NeighborList& pairs, const SweepPlan& plan) {
  const std::size_t n = pairs.offset.size() - 1;
  std::vector<std::uint8_t> shared(n, 0);
  for (std::size_t u = 0; u + 1 < plan.cut.size(); ++u) {
    const std::size_t lo = plan.cut[u], hi = plan.cut[u + 1];
    for (const SweepPlan::Run& run : plan.halo[u])
      for (std::size_t i = run.begin; i < run.end; ++i) {
        shared[i] = 1;
        for (std::uint32_t q = pairs.offset[i]; q < pairs.offset[i + 1]; ++q)
          shared[pairs.index[q]] |= static_cast<std::uint8_t>(pairs.index[q] < lo || pairs.index[q] >= hi);
      }
    for (std::uint32_t q = pairs.offset[lo]; q < pairs.offset[hi]; ++q)
      shared[pairs.index[q]] |= static_cast<std::uint8_t>(pairs.index[q] >= hi);
  }
  return shared;
}

// Each thread's longest run of particles no other thread reads: they may
// move during the sweep.
void plan_inner(const NeighborList& pairs, SweepPlan& plan) {
  const std::vector<std::uint8_t> shared = shared_particles(pairs, plan);
  const std::size_t threads = plan.cut.size() - 1;
  plan.inner.assign(threads, {0, 0});
  for (std::size_t t = 0; t < threads; ++t) {
    SweepPlan::Run& best = plan.inner[t];
    best = {static_cast<std::uint32_t>(plan.cut[t]), static_cast<std::uint32_t>(plan.cut[t])};
    for (std::size_t i = plan.cut[t]; i < plan.cut[t + 1];) {
      std::size_t e = i;
      while (e < plan.cut[t + 1] && !shared[e]) ++e;
      if (e - i > best.end - best.begin) best = {static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(e)};
      i = e + 1;
    }
  }
}

// The work of rows [0, i): their slots, plus a share for a row's own cost.
std::size_t work_below(const NeighborList& pairs, std::size_t i) {
  constexpr std::size_t kRowWork = 2;
  return pairs.offset[i] + kRowWork * i;
}

// Cuts the rows into ranges whose work is in proportion to the threads'
// speeds (equal at first), then plans the halos, inner runs and scratch.
void plan_sweep(const VerletList& vl, std::size_t threads, SweepPlan& plan) {
  const NeighborList& pairs = vl.pairs();
  const std::size_t n = pairs.offset.size() - 1;
  if (plan.speed.size() != threads) plan.speed.assign(threads, 0.0);
  if (plan.seconds.size() != threads) plan.seconds.assign(threads, 0.0);
  const bool learnt = std::all_of(plan.speed.begin(), plan.speed.end(), [](double v) { return v > 0; });
  std::vector<double> share(threads + 1, 0.0);
  for (std::size_t t = 0; t < threads; ++t) share[t + 1] = share[t] + (learnt ? plan.speed[t] : 1.0);
  const auto total = static_cast<double>(work_below(pairs, n));
  plan.cut.assign(threads + 1, n);
  plan.cut[0] = 0;
  std::size_t widest = 0, t = 1;
  for (std::size_t i = 0; i < n; ++i) {
    widest = std::max<std::size_t>(widest, pairs.offset[i + 1] - pairs.offset[i]);
    for (; t < threads && static_cast<double>(work_below(pairs, i)) >= total * share[t] / share[threads]; ++t)
      plan.cut[t] = i;
  }
  plan.halo.resize(threads);
  plan.scratch.resize(threads);
  const std::size_t capacity = std::max(SweepPlan::kBlockSlots, widest);
  for (std::size_t k = 0; k < threads; ++k) {
    plan_halo(pairs, plan.cut[k], plan.cut[k + 1], plan.halo[k]);
    plan.scratch[k].resize((kTermLanes + 1) * capacity);
  }
  plan_inner(pairs, plan);
  plan.capacity = capacity;
  plan.builds = vl.builds();
}

// Each thread's speed (work per second of its last sweep), averaged over
// the last ten steps or so, as ThreadRanges does: the next plan cuts by it.
void learn_speeds(const NeighborList& pairs, SweepPlan& plan) {
  if (plan.cut.size() != plan.speed.size() + 1 || pairs.offset.size() <= plan.cut.back()) return;
  for (std::size_t t = 0; t < plan.speed.size(); ++t) {
    const auto work = static_cast<double>(work_below(pairs, plan.cut[t + 1]) - work_below(pairs, plan.cut[t]));
    if (!(plan.seconds[t] > 0) || !(work > 0)) return;  // nothing to learn from
    const double speed = work / plan.seconds[t];
    plan.speed[t] = plan.speed[t] > 0 ? 0.9 * plan.speed[t] + 0.1 * speed : speed;
    plan.seconds[t] = 0;
  }
}

}  // namespace

void prepare_sweep(const State& s, const VerletList& vl, double dt, std::size_t threads, ForceBuffers& out) {
  out.resize_sweep(s.size());
  const std::size_t flags = 2 * SweepPlan::kFlagStride * threads;
  if (out.sweep.done.size() != flags) out.sweep.done.assign(flags, -1);
  ++out.sweep.epoch;
  learn_speeds(vl.pairs(), out.sweep);
  predict_velocities(s, dt, out);
  if (out.sweep.builds != vl.builds() || out.sweep.cut.size() != threads + 1) plan_sweep(vl, threads, out.sweep);
}

namespace {

// Flag `part` (0: halo, 1: own rows) of a thread's sweep, a cache line each.
std::atomic_ref<std::int64_t> done_flag(SweepPlan& plan, std::size_t thread, std::size_t part) {
  return std::atomic_ref<std::int64_t>(plan.done[SweepPlan::kFlagStride * (2 * thread + part)]);
}

void signal_done(SweepPlan& plan, std::size_t thread, std::size_t part) {
  done_flag(plan, thread, part).store(plan.epoch, std::memory_order_release);
}

void wait_done(SweepPlan& plan, std::size_t thread, std::size_t part) {
  const auto flag = done_flag(plan, thread, part);
  while (flag.load(std::memory_order_acquire) != plan.epoch) spin_pause();
}

}  // namespace

bool sweep_forces(const ForceField& ff, const State& s, const VerletList& vl, const Walls& w, double dt,
                  std::size_t thread, const SweepMove& move, ForceBuffers& out) {
  const double start = omp_get_wtime();
  const SweepPlan& plan = out.sweep;
  const std::size_t lo = plan.cut[thread], hi = plan.cut[thread + 1];
  double* scratch = out.sweep.scratch[thread].data();
  const SweepKernel k{slot_kernel(ff, s, vl, w, scratch),
                      contact_kernel(ff, s, w, dt, out),
                      ff.near,
                      vl.pairs().offset.data(),
                      vl.pairs().index.data(),
                      out.sums.data(),
                      out.p_diss.data(),
                      scratch + kTermLanes * plan.capacity,
                      plan.capacity,
                      s.size()};
  if (!out.sweep.cleared) clear_moved(out.sums.data(), out.p_wall.data(), lo, hi);
  for (const SweepPlan::Run& run : plan.halo[thread]) sweep_halo(k, run.begin, run.end, lo, hi);
  signal_done(out.sweep, thread, 0);
  const bool stale = sweep_own(k, wall_kernel(ff, s, w, dt, out.terms.data(), out), wall_rows(vl, lo, hi), lo, hi,
                               plan.inner[thread], move);
  signal_done(out.sweep, thread, 1);
  out.sweep.seconds[thread] = omp_get_wtime() - start;
  return stale;
}

bool sweep_move_rest(std::size_t thread, const SweepMove& move, ForceBuffers& out) {
  SweepPlan& plan = out.sweep;
  const std::size_t lo = plan.cut[thread], hi = plan.cut[thread + 1];
  // Who may read this thread's shared particles: the halos of the others
  // (their rows' slots reach any lower range) and the own rows of the lower
  // threads (row i < j reads partner j).
  for (std::size_t u = 0; u + 1 < plan.cut.size(); ++u) {
    if (u != thread) wait_done(plan, u, 0);
    if (u < thread) wait_done(plan, u, 1);
  }
  const SweepPlan::Run inner = plan.inner[thread];
  const bool front = lo < inner.begin && move_and_clear(move, out.sums.data(), out.p_wall.data(), lo, inner.begin);
  const bool back = inner.end < hi && move_and_clear(move, out.sums.data(), out.p_wall.data(), inner.end, hi);
  return front || back;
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
        e += spring_energy(h, ff.contact.k);
        o = std::max(o, -h);
        ++c;
      }
    }
    for (const double gap : {(s.z[i] - w.zlo) - r, (w.zhi - s.z[i]) - r})
      if (gap < 0) {
        e += spring_energy(gap, ff.contact.k);
        o = std::max(o, -gap);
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
