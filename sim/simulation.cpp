#include "simulation.hpp"

#include <algorithm>
#include <cmath>

#include "cell_order.hpp"
#include "granvdw/error.hpp"
#include "granvdw/parallel.hpp"

namespace granvdw {

namespace {

// a^n = F^n/m - g from the summed forces, v^{n+1/2} = v^{n-1/2} + dt a^n,
// r^{n+1} = r^n + dt v^{n+1/2}, wrapped in x, y, for particles [begin, end);
// returns whether one left its Verlet-list reach. (a^n becomes the state's
// a^{n-1} by a buffer swap after the loop, not a copy.) Branch-free, so that
// it vectorises; cloned like the force kernels.
struct MoveKernel {
  double *x, *y, *z, *vx, *vy, *vz, *diss, *work, *ax, *ay, *az, *px, *py, *pz;  // p: u^{n+1}
  const double *force, *pd, *pw, *rx, *ry, *rz;
  double dt, hdt, lx, ly, limit2, inv_m, g;
};

__attribute__((target_clones("avx512f", "avx2", "default"))) bool move_range(const MoveKernel& k, std::size_t begin,
                                                                              std::size_t end) {
  double *__restrict x = k.x, *__restrict y = k.y, *__restrict z = k.z;
  double *__restrict vx = k.vx, *__restrict vy = k.vy, *__restrict vz = k.vz;
  double *__restrict diss = k.diss, *__restrict work = k.work;
  double *__restrict ax = k.ax, *__restrict ay = k.ay, *__restrict az = k.az;
  double *__restrict px = k.px, *__restrict py = k.py, *__restrict pz = k.pz;
  const double *__restrict force = k.force, *__restrict pd = k.pd, *__restrict pw = k.pw;
  const double *__restrict rx = k.rx, *__restrict ry = k.ry, *__restrict rz = k.rz;
  const double dt = k.dt, hdt = k.hdt, lx = k.lx, ly = k.ly, hx = 0.5 * lx, hy = 0.5 * ly, limit2 = k.limit2;
  const double inv_m = k.inv_m, g = k.g;
  int stale = 0;
#pragma omp simd reduction(| : stale)
  for (std::size_t i = begin; i < end; ++i) {
    const double* f = force + kTermLanes * i;
    const double a_x = f[0] * inv_m, a_y = f[1] * inv_m, a_z = f[2] * inv_m - g;
    ax[i] = a_x;
    ay[i] = a_y;
    az[i] = a_z;
    const double ux = vx[i] + dt * a_x, uy = vy[i] + dt * a_y, uz = vz[i] + dt * a_z;
    double nx = x[i] + dt * ux, ny = y[i] + dt * uy;
    const double nz = z[i] + dt * uz;
    const double over_x = nx >= lx ? -lx : 0.0, over_y = ny >= ly ? -ly : 0.0;
    nx += nx < 0 ? lx : over_x;
    ny += ny < 0 ? ly : over_y;
    x[i] = nx;
    y[i] = ny;
    z[i] = nz;
    vx[i] = ux;
    vy[i] = uy;
    vz[i] = uz;
    px[i] = ux + hdt * a_x;  // as pair_forces forms u from the state
    py[i] = uy + hdt * a_y;
    pz[i] = uz + hdt * a_z;
    diss[i] += dt * pd[i];
    work[i] += dt * pw[i];
    const double dx = nearest_image(nx - rx[i], hx, lx), dy = nearest_image(ny - ry[i], hy, ly);
    const double dz = nz - rz[i];
    stale |= dx * dx + dy * dy + dz * dz > limit2;
  }
  return stale != 0;
}

// move_range for the sweep, which knows its kernel only as a pointer.
bool move_part(const void *kernel, std::size_t begin, std::size_t end) {
  return move_range(*static_cast<const MoveKernel *>(kernel), begin, end);
}

MoveKernel move_kernel(State& s, ForceBuffers& f, const VerletList& vl, const Params& p, double g) {
  return {s.x.data(),  s.y.data(),  s.z.data(),  s.vx.data(), s.vy.data(), s.vz.data(),
          s.dissipated.data(), s.wall_work.data(), f.ax.data(), f.ay.data(), f.az.data(),
          f.ux.data(), f.uy.data(), f.uz.data(),
          f.sums.data(), f.p_diss.data(), f.p_wall.data(),
          vl.ref_x().data(), vl.ref_y().data(), vl.ref_z().data(),
          p.run.dt,    0.5 * p.run.dt, p.slab.lx, p.slab.ly, vl.rebuild_distance2(), 1 / p.particles.m, g};
}

// The walls stroke within [-A, A] and [L - A, L + A] and act on centres
// closer than d/2 + near; a margin of 0.01 d covers rounding.
WallReach wall_reach(const Params& p, const ForceField& ff) {
  const double reach = std::fabs(p.drive.amplitude) + 0.5 * p.particles.d + ff.near + 0.01 * p.particles.d;
  return {reach, p.slab.L - reach};
}

}  // namespace

Simulation::Simulation(const Config& config, State initial)
    : p_(derive(config)), ff_(p_), drive_{p_.drive.amplitude, p_.drive.omega, p_.slab.L}, s_(std::move(initial)),
      verlet_(ff_.r_cut, config.neighbor.skin * p_.particles.d, ff_.d + ff_.near, wall_reach(p_, ff_)) {
}

Box Simulation::box() const {
  const double t = time();
  return Box{p_.slab.lx, p_.slab.ly, drive_.bottom(t), drive_.top(t)};
}

double Simulation::gravity(double t) const {
  if (p_.gravity.g == 0) return 0;
  return p_.gravity.ramp_time > 0 ? p_.gravity.g * std::min(1.0, t / p_.gravity.ramp_time) : p_.gravity.g;
}

Walls Simulation::walls() const {
  const double t = time();
  return Walls{drive_.bottom(t), drive_.top(t), drive_.velocity(t), p_.slab.lx, p_.slab.ly};
}

// Before each build the particles are put in the list's cell order
// (cell_order.hpp): neighbours in space become neighbours in memory, so the
// pair loop's reads of partners and the gather of reactions stay in cache,
// and the list is built from runs of consecutive indices.
void Simulation::update_list(const Walls& w) {
  const Box b{p_.slab.lx, p_.slab.ly, w.zlo, w.zhi};
  const bool rebuild = check_list_ ? verlet_.needs_rebuild(s_, b) : stale_list_;
  check_list_ = stale_list_ = false;
  if (!rebuild) return;
  CellOrder cells;
  cells.compute(s_.x, s_.y, s_.z, b, verlet_.reach());
  if (!cells.sorted()) {
    f_.predicted = false;
    const std::vector<std::uint32_t> order = cells.order();
    s_.reorder(order);
    cells.permute(order);
  }
  verlet_.build(s_, b, cells);
}

State Simulation::state_by_id() const {
  State out = s_;
  const auto dst = out.fields();
  const auto src = s_.fields();
  for (std::size_t f = 0; f < dst.size(); ++f)
    for (std::size_t k = 0; k < s_.size(); ++k) (*dst[f])[s_.id[k]] = (*src[f])[k];
  for (std::size_t k = 0; k < s_.size(); ++k) out.id[k] = static_cast<std::uint32_t>(k);
  return out;
}

std::array<std::vector<double>, 6> Simulation::frame_by_id() const {
  const std::size_t n = s_.size();
  std::array<std::vector<double>, 6> out;
  const std::array<const std::vector<double>*, 6> src{&s_.x, &s_.y, &s_.z, &u_[0], &u_[1], &u_[2]};
  for (std::size_t f = 0; f < 6; ++f) {
    out[f].resize(n);
    for (std::size_t k = 0; k < n; ++k) out[f][s_.id[k]] = (*src[f])[k];
  }
  return out;
}

void Simulation::advance(bool measure) {
  if (measure) {
    compute(true);
    move();
    return;
  }
  const Walls w = walls();
  update_list(w);
  const std::size_t n = s_.size();
  if (verlet_.sweeps()) {
    sweep_step(w);
    return;
  }
  pair_forces(ff_, s_, verlet_, w, p_.run.dt, f_);
  const MoveKernel mover = move_kernel(s_, f_, verlet_, p_, gravity(time()));
  // Per chunk of particles: their forces, then their move, while the chunk's
  // data is still in cache.
  finish_step(f_.gather_ranges.run(n, [&](std::size_t begin, std::size_t end) {
    gather_forces(ff_, s_, verlet_, w, p_.run.dt, begin, end, f_);
    return move_range(mover, begin, end);
  }));
}

// The fused sweep (forces.hpp) on fixed ranges; each thread moves its inner
// particles as the sweep passes them, the rest once the threads that read
// their positions and u are done with them (no barrier for all).
void Simulation::sweep_step(const Walls &w) {
  const std::size_t parts = sweep_parts(s_.size());
  prepare_sweep(s_, verlet_, p_.run.dt, parts, f_);
  const MoveKernel mover = move_kernel(s_, f_, verlet_, p_, gravity(time()));
  const SweepMove move{move_part, &mover};
  const bool stale = run_sweep_parts(
      parts, [&](std::size_t t) { return sweep_forces(ff_, s_, verlet_, w, p_.run.dt, t, move, f_); },
      [&](std::size_t t) { return sweep_move_rest(t, move, f_); });
  f_.sweep.cleared = true;
  finish_step(stale);
}

void Simulation::compute(bool measure) {
  const double t = time(), dt = p_.run.dt, g = gravity(t);
  const Walls w = walls();
  update_list(w);
  compute_accelerations(ff_, s_, verlet_, w, g, dt, f_);
  if (measure)
    thermo_ = assemble_thermo(s_, f_, measure_contacts(ff_, s_, verlet_, w), {s_.step, t, dt, p_.particles.m, g, w},
                              u_);
}

void Simulation::move() {
  const std::size_t n = s_.size();
  // Recomputes a^n from the forces as compute() did (the same operations).
  const MoveKernel mover = move_kernel(s_, f_, verlet_, p_, gravity(time()));
  finish_step(f_.move_ranges.run(n, [&](std::size_t begin, std::size_t end) {
    return move_range(mover, begin, end);
  }));
}

void Simulation::finish_step(bool stale) {
  s_.ax.swap(f_.ax);
  s_.ay.swap(f_.ay);
  s_.az.swap(f_.az);
  stale_list_ = stale;
  f_.predicted = true;  // the move formed u^{n+1}
  ++s_.step;
}

}  // namespace granvdw
