#include "simulation.hpp"

#include <algorithm>

#include "granvdw/error.hpp"
#include "granvdw/parallel.hpp"

namespace granvdw {

Simulation::Simulation(const Config& config, State initial)
    : p_(derive(config)), ff_(p_), drive_{p_.amplitude, p_.omega, p_.L}, s_(std::move(initial)),
      verlet_(ff_.r_cut, config.neighbor.skin * p_.d) {
  const std::size_t n = s_.size();
  for (auto* v : {&ax_, &ay_, &az_, &p_diss_, &p_wall_}) v->assign(n, 0.0);
}

Box Simulation::box() const {
  const double t = time();
  return Box{p_.lx, p_.ly, drive_.bottom(t), drive_.top(t)};
}

double Simulation::gravity(double t) const {
  if (p_.g == 0) return 0;
  return p_.ramp_time > 0 ? p_.g * std::min(1.0, t / p_.ramp_time) : p_.g;
}

void Simulation::compute(bool measure) {
  const std::size_t n = s_.size();
  const double t = time(), dt = p_.dt, g = gravity(t);
  const Walls w{drive_.bottom(t), drive_.top(t), drive_.velocity(t), p_.lx, p_.ly};
  const Box b{p_.lx, p_.ly, w.zlo, w.zhi};
  verlet_.update(s_, b);
  const NeighborList& nl = verlet_.list();
  compute_accelerations(ff_, s_, nl, w, g, dt, ax_.data(), ay_.data(), az_.data(), p_diss_.data(),
                        p_wall_.data());

  if (measure) {
    const Contacts c = measure_contacts(ff_, s_, nl, w);
    ux_.resize(n);
    uy_.resize(n);
    uz_.resize(n);
    double ke = 0, diss = 0, work = 0, zsum = 0;
    for (std::size_t i = 0; i < n; ++i) {
      ux_[i] = s_.vx[i] + 0.5 * dt * ax_[i];
      uy_[i] = s_.vy[i] + 0.5 * dt * ay_[i];
      uz_[i] = s_.vz[i] + 0.5 * dt * az_[i];
      ke += ux_[i] * ux_[i] + uy_[i] * uy_[i] + uz_[i] * uz_[i];
      // Step n's power acts over [t^{n-1/2}, t^{n+1/2}]: half of it is in E^n.
      diss += s_.dissipated[i] + 0.5 * dt * p_diss_[i];
      work += s_.wall_work[i] + 0.5 * dt * p_wall_[i];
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

void Simulation::move() {
  const std::size_t n = s_.size();
  const double dt = p_.dt, lx = p_.lx, ly = p_.ly;
#pragma omp parallel for schedule(static) if (n >= kMinParallel)
  for (std::size_t i = 0; i < n; ++i) {
    s_.vx[i] += dt * ax_[i];
    s_.vy[i] += dt * ay_[i];
    s_.vz[i] += dt * az_[i];
    double x = s_.x[i] + dt * s_.vx[i], y = s_.y[i] + dt * s_.vy[i];
    x += x < 0 ? lx : (x >= lx ? -lx : 0.0);
    y += y < 0 ? ly : (y >= ly ? -ly : 0.0);
    s_.x[i] = x;
    s_.y[i] = y;
    s_.z[i] += dt * s_.vz[i];
    s_.ax[i] = ax_[i];
    s_.ay[i] = ay_[i];
    s_.az[i] = az_[i];
    s_.dissipated[i] += dt * p_diss_[i];
    s_.wall_work[i] += dt * p_wall_[i];
  }
  ++s_.step;
}

}  // namespace granvdw
