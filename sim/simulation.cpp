#include "simulation.hpp"

#include <algorithm>

#include "granvdw/error.hpp"
#include "granvdw/parallel.hpp"

namespace granvdw {

Simulation::Simulation(const Config& config, State initial)
    : p_(derive(config)), ff_(p_), drive_{p_.amplitude, p_.omega, p_.L}, s_(std::move(initial)),
      verlet_(ff_.r_cut, config.neighbor.skin * p_.d) {
}

Box Simulation::box() const {
  const double t = time();
  return Box{p_.lx, p_.ly, drive_.bottom(t), drive_.top(t)};
}

double Simulation::gravity(double t) const {
  if (p_.g == 0) return 0;
  return p_.ramp_time > 0 ? p_.g * std::min(1.0, t / p_.ramp_time) : p_.g;
}

Walls Simulation::walls_now() const {
  const double t = time();
  return Walls{drive_.bottom(t), drive_.top(t), drive_.velocity(t), p_.lx, p_.ly};
}

void Simulation::update_list(const Walls& w) {
  const Box b{p_.lx, p_.ly, w.zlo, w.zhi};
  if (check_list_) {
    verlet_.update(s_, b);
    check_list_ = false;
  } else if (stale_list_) {
    verlet_.build(s_, b);
  }
  stale_list_ = false;
}

void Simulation::advance(bool measure) {
  if (measure) {
    compute(true);
    move();
    return;
  }
  const Walls w = walls_now();
  update_list(w);
  pair_and_wall_forces(ff_, s_, verlet_, w, p_.dt, f_);
  const std::size_t n = s_.size();
  const double inv_m = 1 / p_.m, g = gravity(time());
  bool stale = false;
#pragma omp parallel for schedule(static) reduction(|| : stale) if (n >= kMinParallel)
  for (std::size_t i = 0; i < n; ++i) {
    gather_acceleration(verlet_, i, inv_m, g, f_);
    stale = move_particle(i) || stale;
  }
  stale_list_ = stale;
  ++s_.step;
}

void Simulation::compute(bool measure) {
  const std::size_t n = s_.size();
  const double t = time(), dt = p_.dt, g = gravity(t);
  const Walls w = walls_now();
  update_list(w);
  compute_accelerations(ff_, s_, verlet_, w, g, dt, f_);
  const auto &ax = f_.ax, &ay = f_.ay, &az = f_.az;

  if (measure) {
    const Contacts c = measure_contacts(ff_, s_, verlet_, w);
    ux_.resize(n);
    uy_.resize(n);
    uz_.resize(n);
    double ke = 0, diss = 0, work = 0, zsum = 0;
    for (std::size_t i = 0; i < n; ++i) {
      ux_[i] = s_.vx[i] + 0.5 * dt * ax[i];
      uy_[i] = s_.vy[i] + 0.5 * dt * ay[i];
      uz_[i] = s_.vz[i] + 0.5 * dt * az[i];
      ke += ux_[i] * ux_[i] + uy_[i] * uy_[i] + uz_[i] * uz_[i];
      // Step n's power acts over [t^{n-1/2}, t^{n+1/2}]: half of it is in E^n.
      diss += s_.dissipated[i] + 0.5 * dt * f_.p_diss[i];
      work += s_.wall_work[i] + 0.5 * dt * f_.p_wall[i];
      zsum += s_.z[i];
    }
    thermo_.step = s_.step;
    thermo_.time = t;
    thermo_.kinetic = 0.5 * p_.m * ke;
    thermo_.elastic = c.elastic;
    thermo_.vdw = c.vdw;
    thermo_.gravity = p_.m * g * zsum;
    thermo_.total = thermo_.kinetic + c.elastic + c.vdw + thermo_.gravity;
    thermo_.dissipated = diss;
    thermo_.wall_work = work;
    thermo_.pair_contacts = c.pair_contacts;
    thermo_.wall_contacts = c.wall_contacts;
    thermo_.bonds = c.bonds;
    thermo_.max_overlap = c.max_overlap;
    thermo_.zlo = w.zlo;
    thermo_.zhi = w.zhi;
  }
}

bool Simulation::move_particle(std::size_t i) {
  const double dt = p_.dt, lx = p_.lx, ly = p_.ly;
  s_.vx[i] += dt * f_.ax[i];
  s_.vy[i] += dt * f_.ay[i];
  s_.vz[i] += dt * f_.az[i];
  double x = s_.x[i] + dt * s_.vx[i], y = s_.y[i] + dt * s_.vy[i];
  x += x < 0 ? lx : (x >= lx ? -lx : 0.0);
  y += y < 0 ? ly : (y >= ly ? -ly : 0.0);
  s_.x[i] = x;
  s_.y[i] = y;
  s_.z[i] += dt * s_.vz[i];
  s_.ax[i] = f_.ax[i];
  s_.ay[i] = f_.ay[i];
  s_.az[i] = f_.az[i];
  s_.dissipated[i] += dt * f_.p_diss[i];
  s_.wall_work[i] += dt * f_.p_wall[i];
  return verlet_.displacement2(s_, Box{lx, ly, 0, 0}, i) > verlet_.rebuild_distance2();
}

void Simulation::move() {
  const std::size_t n = s_.size();
  bool stale = false;
#pragma omp parallel for schedule(static) reduction(|| : stale) if (n >= kMinParallel)
  for (std::size_t i = 0; i < n; ++i) stale = move_particle(i) || stale;
  stale_list_ = stale;
  ++s_.step;
}

}  // namespace granvdw
