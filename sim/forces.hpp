#pragma once
// Force kernel: linear spring-dashpot contacts, Hamaker attraction, walls and
// gravity over a half Verlet list, each pair evaluated once (docs/model.md 2.1-2.4).
// The laws themselves, with their sign convention and sources, are in
// granvdw/contact_law.hpp and granvdw/vdw.hpp; this file only arranges them.
#include <omp.h>

#include <algorithm>

#include "chunks.hpp"
#include "granvdw/contact_law.hpp"
#include "granvdw/params.hpp"
#include "granvdw/vdw.hpp"
#include "state.hpp"
#include "verlet_list.hpp"

namespace granvdw {

struct ForceField {
  double d = 0, m = 0;
  ContactParams contact;
  // Gaps below which a pair may be in contact for part of the step (see
  // contact_fraction in contact_law.hpp): closing speeds up to 0.01 d per step,
  // 0.7 m/s at the defaults, 70 times the drive velocity. A faster pair
  // just falls back to plain sampling.
  double near = 0;
  double r_cut = 0;  // kernel range: the vdW range, at least d + near
  Vdw vdw;
  explicit ForceField(const Params& p)
      : d(p.particles.d), m(p.particles.m), contact(p.contact), near(0.01 * d), r_cut(std::max(p.r_cut, d + near)),
        vdw(p.vdw, d) {}
  ForceField() = default;
};

// Minimum image of a coordinate difference (|dx| < 1.5 l), rounding as
// Box::minimum_image, as two selects that vector lanes can run.
inline double nearest_image(double dx, double half, double l) { return minimum_image(dx, half, l); }

struct Walls {
  double zlo, zhi, velocity;
  double lx, ly;
};

// How the threads share a fused sweep (sweep_forces), fixed for a list
// build (cut by the threads' measured speeds): thread t owns the rows and particles [cut[t], cut[t + 1]) and first
// replays its halo, the runs of lower rows with partners it owns, for their
// reactions onto its particles.
struct SweepPlan {
  static constexpr std::size_t kBlockSlots = 512;  // slots per block: forces in L1
  struct Run {
    std::uint32_t begin, end;
  };
  std::vector<std::size_t> cut;
  std::vector<std::vector<Run>> halo;
  std::vector<Run> inner;  // per thread: particles no other thread reads, moved during the sweep
  // Per thread: the time of its last sweep, its speed (work per second,
  // averaged). The cuts follow the speeds; the results do not depend on them.
  std::vector<double> seconds, speed;
  std::vector<std::vector<double>> scratch;  // per thread: a block's forces, then its powers
  std::size_t capacity = 0;                  // slots a scratch holds
  std::int64_t builds = -1;                  // the list build planned for
  // Per thread, a cache line apart: the sweep (epoch) whose halo, then own
  // rows, it has finished. A thread moves the particles other threads read
  // once those are done with them, without a barrier for all.
  static constexpr std::size_t kFlagStride = 8;  // int64 per cache line
  std::int64_t epoch = 0;
  std::vector<std::int64_t> done;  // 2 flags per thread, kFlagStride apart
  // Whether the force sums and wall powers are all zero, as a sweep leaves
  // them (its moves clear what they read), so the next need not.
  bool cleared = false;
};

// Outputs of the force kernel, reused from step to step.
struct ForceBuffers {
  std::vector<double> ax, ay, az;  // a^n
  std::vector<double> p_diss;      // dashpot power, each pair's charged to its first partner
  std::vector<double> p_wall;      // power the walls deliver
  // u^n = v^{n-1/2} + dt/2 a^{n-1}, the velocity the pair dashpots see, as
  // the move forms it for the next step (the same operations); `predicted`
  // says they belong to the state as it is (not after a reorder).
  std::vector<double> ux, uy, uz;
  bool predicted = false;
  // The force terms of VerletList::terms(), kTermLanes each: x, y, z, then
  // for a pair slot its gap h (+inf beyond the cut-off), which marks the
  // slots near contact. Four lanes make a term one vector load. The sweep
  // needs none of the slots' terms nor the near scratch below: it keeps
  // only the walls' terms, of particle i at kTermLanes i.
  std::vector<double> terms;
  std::vector<double> sums;  // kTermLanes per particle: the force on it, the sum of its terms
  // Scratch, one per slot: the slots near contact, their partners, forces
  // and dashpot power.
  std::vector<std::uint32_t> near_slot, near_first, near_second;
  std::vector<double> near_fx, near_fy, near_fz, near_power;
  // How each loop shares the particles among threads, learnt step by step:
  // the pair pass, the gather (with the move or the accelerations), the move.
  ThreadRanges pair_ranges, gather_ranges, move_ranges;
  // Kernels for dense chunks (a plug), chosen per chunk; results are the
  // same either way (tests/sim/dense_test.cpp compares): a chunk whose
  // touching slots are at least dense_share of its slots runs the one-pass
  // pair kernel, one whose rows hold at least row_sum_terms terms on average
  // sums row by row.
  double dense_share = 0.5, row_sum_terms = 8;
  SweepPlan sweep;
  void resize(std::size_t n, std::size_t pairs);  // for the two passes
  void resize_sweep(std::size_t n);               // for the sweep
};
inline constexpr std::size_t kTermLanes = 4;

// Forces F(r^n, u^n) with the dashpot velocity predicted as
// u^n = v^{n-1/2} + dt/2 a^{n-1} (docs/model.md 3), in two passes. Pass 1
// (pair_forces) evaluates each pair once and stores its force by slot, and
// charges the pair dashpots' power to the first partners. Pass 2
// (gather_forces, for a range of particles) adds the walls and gives each
// particle the sum of its terms (ForceBuffers::sums), in the fixed order of
// its row: the same sums for any thread count. A fused time step runs pass 2
// together with the move, which forms a^n; compute_accelerations forms it
// for a measured step (with the sweep below where VerletList::sweeps()).
void pair_forces(const ForceField& ff, const State& s, const VerletList& vl, const Walls& w, double dt,
                 ForceBuffers& out);
void gather_forces(const ForceField& ff, const State& s, const VerletList& vl, const Walls& w, double dt,
                   std::size_t begin, std::size_t end, ForceBuffers& out);
void compute_accelerations(const ForceField& ff, const State& s, const VerletList& vl, const Walls& w,
                           double g, double dt, ForceBuffers& out);

// The fused sweep, for dense lists (a plug): forces F(r^n, u^n) from the
// same pair forces as pair_forces, in one pass over the slots. Rows go in
// ascending blocks; a block's pair forces f (dense_slots) land in an L1
// scratch, and then, in slot order, +f adds to its row's sum and -f to its
// partner's. So a particle's sum gathers the reactions of the lower rows
// (ascending), then its own slots, then its walls: another order than
// VerletList::terms() (own slots first), so sums differ from gather_forces's
// by rounding. A list that sweeps() (VerletList) therefore takes the sweep in every step,
// measured (compute_accelerations) or not, and the choice depends on the
// list only, not on the threads: the trajectory depends on neither. Keeping
// the sparse path's order keeps its speed (reactions first cost the gas and
// cluster states ~5 %: docs/performance.md). A thread's particles [cut[t], cut[t + 1]) get the reactions from other
// threads' rows by recomputing those rows (its halo), so no sum is written
// by two threads and the order is the same for any thread count. The move
// (x, v and u of a particle) runs during the sweep for a thread's inner
// particles, whose data no later row and no other thread reads, and for the
// rest (sweep_move_rest) once the threads that read them are done: every
// other thread's halo, the own rows of the lower threads. prepare_sweep
// runs once (serial) before the threads' sweep_forces. Both return whether
// a moved particle left its list reach.
struct SweepMove {  // moves particles [begin, end); none without run (a measured step)
  bool (*run)(const void* kernel, std::size_t begin, std::size_t end) = nullptr;
  const void* kernel = nullptr;
  bool operator()(std::size_t begin, std::size_t end) const { return run(kernel, begin, end); }
};
// Parts a sweep of n particles is cut into: one per thread, from kMinParallel.
inline std::size_t sweep_parts(std::size_t n) {
  return n >= kMinParallel ? static_cast<std::size_t>(omp_get_max_threads()) : 1;
}
// In one parallel region, first(t) for each part t, then second(t): each
// thread its own part, or several in turn if the runtime gives fewer
// threads (so every part's first() runs before any thread waits in a
// second()). Returns whether any call returned true.
template <class First, class Second>
bool run_sweep_parts(std::size_t parts, First&& first, Second&& second) {
  bool any = false;
#pragma omp parallel num_threads(static_cast <int>(parts)) reduction(|| : any)
  {
    const auto own = static_cast<std::size_t>(omp_get_thread_num());
    const auto stride = static_cast<std::size_t>(omp_get_num_threads());
    for (std::size_t t = own; t < parts; t += stride) any = first(t) || any;
    for (std::size_t t = own; t < parts; t += stride) any = second(t) || any;
  }
  return any;
}
void prepare_sweep(const State& s, const VerletList& vl, double dt, std::size_t threads, ForceBuffers& out);
bool sweep_forces(const ForceField& ff, const State& s, const VerletList& vl, const Walls& w, double dt,
                  std::size_t thread, const SweepMove& move, ForceBuffers& out);
bool sweep_move_rest(std::size_t thread, const SweepMove& move, ForceBuffers& out);

// What thermo output reports about the configuration r^n.
struct Contacts {
  double elastic = 0;   // J, pair and wall springs
  double vdw = 0;       // J
  std::int64_t pair_contacts = 0, wall_contacts = 0, bonds = 0;  // bonds: gap < h_cut
  double max_overlap = 0;  // in units of d
};
Contacts measure_contacts(const ForceField& ff, const State& s, const VerletList& vl, const Walls& w);

}  // namespace granvdw
