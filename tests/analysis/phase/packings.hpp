#pragma once
// Synthetic configurations for the phase tests, in a slab periodic in x and
// y between two walls (a centre keeps d/2 from each):
// - crystal plugs (fcc, hcp) cut from tests/analysis/lattices.hpp;
// - jammed random packings: random centres in a region, overlaps removed by
//   FIRE minimisation of the harmonic soft-sphere energy (the standard way to
//   make random close packing); above phi_J ~ 0.64 they stay jammed with
//   small overlaps, below it they relax to an unjammed random packing;
// - random gas: non-overlapping centres with gaps of at least 0.05 d, so
//   that no two count as neighbours at r_c = 1.01 d.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>
#include <vector>

#include "analysis/lattices.hpp"
#include "frame.hpp"
#include "granvdw/neighbor_list.hpp"

namespace granvdw::packing {

struct Region {   // in the frame's units (m)
  double x0, x1;  // x0 = x1 = 0: all of x (periodic)
  double z0, z1;  // centres stay within [z0 + d/2, z1 - d/2]
};

inline double volume_fraction_count(double phi, double volume, double d) {
  return std::round(phi * volume / (std::numbers::pi / 6 * d * d * d));
}

// n soft spheres in a region whose boundaries act as walls. Energy: sum over
// pairs of (1 - r/d)^2 / 2 plus the walls'; forces are dimensionless, and the
// FIRE time step carries a factor d so that positions stay in metres.
struct SoftSpheres {
  SoftSpheres(const Frame& f, Region r, std::size_t count)
      : box(f.box),
        d(f.diameter),
        n(count),
        periodic_x(r.x0 == r.x1),
        xlo(periodic_x ? 0 : r.x0 + 0.5 * d),
        xhi(periodic_x ? f.box.lx : r.x1 - 0.5 * d),
        zlo(r.z0 + 0.5 * d),
        zhi(r.z1 - 0.5 * d),
        x(n),
        y(n),
        z(n),
        vx(n, 0),
        vy(n, 0),
        vz(n, 0),
        fx(n),
        fy(n),
        fz(n) {}

  // The pair list has a skin of 0.2 d: it is rebuilt once a particle has
  // moved 0.1 d since the last build.
  bool moved_far() const {
    if (x0.empty()) return true;
    for (std::size_t i = 0; i < n; ++i) {
      const double dx = x[i] - x0[i], dy = y[i] - y0[i], dz = z[i] - z0[i];
      if (dx * dx + dy * dy + dz * dz > 0.01 * d * d) return true;
    }
    return false;
  }

  void update_list() {
    if (!moved_far()) return;
    for (std::size_t i = 0; i < n; ++i) {
      x[i] = Box::wrap(x[i], box.lx);
      y[i] = Box::wrap(y[i], box.ly);
    }
    build_neighbor_list(x, y, z, box, 1.2 * d, nl);
    x0 = x;
    y0 = y;
    z0 = z;
  }

  // The forces; returns the largest.
  double forces() {
    update_list();
    double fmax = 0;
    for (std::size_t i = 0; i < n; ++i) {
      fx[i] = fy[i] = fz[i] = 0;
      for (std::uint32_t j : nl.of(i)) {
        double dx = x[i] - x[j], dy = y[i] - y[j];
        const double dz = z[i] - z[j];
        box.minimum_image(dx, dy);
        const double rr = std::sqrt(dx * dx + dy * dy + dz * dz);
        if (rr >= d) continue;
        const double s = (1 - rr / d) / rr;
        fx[i] += s * dx;
        fy[i] += s * dy;
        fz[i] += s * dz;
      }
      if (z[i] < zlo) fz[i] += (zlo - z[i]) / d;
      if (z[i] > zhi) fz[i] -= (z[i] - zhi) / d;
      if (!periodic_x && x[i] < xlo) fx[i] += (xlo - x[i]) / d;
      if (!periodic_x && x[i] > xhi) fx[i] -= (x[i] - xhi) / d;
      fmax = std::max(fmax, std::sqrt(fx[i] * fx[i] + fy[i] * fy[i] + fz[i] * fz[i]));
    }
    return fmax;
  }

  // FIRE (Bitzek et al. 2006, PRL 97:170201, doi:10.1103/PhysRevLett.97.170201)
  // with its published parameters, to a largest force of 1e-5.
  void minimise() {
    double dt = 0.05 * d, alpha = 0.1;
    int downhill = 0;
    for (int step = 0; step < 20000; ++step) {
      if (forces() < 1e-5) break;
      double power = 0, vv = 0, ff = 0;
      for (std::size_t i = 0; i < n; ++i) {
        power += fx[i] * vx[i] + fy[i] * vy[i] + fz[i] * vz[i];
        vv += vx[i] * vx[i] + vy[i] * vy[i] + vz[i] * vz[i];
        ff += fx[i] * fx[i] + fy[i] * fy[i] + fz[i] * fz[i];
      }
      const double mix = ff > 0 ? std::sqrt(vv / ff) : 0;
      for (std::size_t i = 0; i < n; ++i) {
        vx[i] = (1 - alpha) * vx[i] + alpha * mix * fx[i];
        vy[i] = (1 - alpha) * vy[i] + alpha * mix * fy[i];
        vz[i] = (1 - alpha) * vz[i] + alpha * mix * fz[i];
      }
      if (power > 0 && ++downhill > 5) {
        dt = std::min(dt * 1.1, 0.5 * d);
        alpha *= 0.99;
      } else if (power <= 0) {
        downhill = 0;
        dt *= 0.5;
        alpha = 0.1;
        std::fill(vx.begin(), vx.end(), 0.0);
        std::fill(vy.begin(), vy.end(), 0.0);
        std::fill(vz.begin(), vz.end(), 0.0);
      }
      move(dt);
    }
  }

  void move(double dt) {
    for (std::size_t i = 0; i < n; ++i) {
      vx[i] += dt * fx[i] / d;
      vy[i] += dt * fy[i] / d;
      vz[i] += dt * fz[i] / d;
      x[i] += dt * vx[i];
      y[i] += dt * vy[i];
      z[i] += dt * vz[i];
    }
  }

  Box box;
  double d;
  std::size_t n;
  bool periodic_x;
  double xlo, xhi, zlo, zhi;
  std::vector<double> x, y, z, vx, vy, vz, fx, fy, fz;
  std::vector<double> x0, y0, z0;  // positions at the last list build
  NeighborList nl;
};

// Appends n jammed (or, below phi_J, relaxed) random spheres to `f`, which
// holds none yet in the region. Boundaries of the region act as walls while
// minimising; particles already in `f` are not moved and not seen.
inline void add_jammed(Frame& f, Region r, std::size_t n, std::uint64_t seed) {
  SoftSpheres s(f, r, n);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  for (std::size_t i = 0; i < n; ++i) {
    s.x[i] = s.xlo + (s.xhi - s.xlo) * u(rng);
    s.y[i] = f.box.ly * u(rng);
    s.z[i] = s.zlo + (s.zhi - s.zlo) * u(rng);
  }
  s.minimise();
  const double d = f.diameter;
  for (std::size_t i = 0; i < n; ++i) {
    f.x.push_back(Box::wrap(s.x[i], f.box.lx));
    f.y.push_back(Box::wrap(s.y[i], f.box.ly));
    f.z.push_back(std::clamp(s.z[i], f.box.zlo + 0.5 * d, f.box.zhi - 0.5 * d));
  }
}

// Appends n gas centres in the region, at least 1.05 d from every centre of `f`.
inline void add_gas(Frame& f, Region r, std::size_t n, std::mt19937_64& rng) {
  const double d = f.diameter, gap = 1.05 * d;
  const bool periodic_x = r.x0 == r.x1;
  std::uniform_real_distribution<double> u(0, 1);
  for (std::size_t placed = 0, tries = 0; placed < n; ++tries) {
    if (tries > 1000 * n) throw std::runtime_error("gas does not fit");
    const double x = periodic_x ? f.box.lx * u(rng) : r.x0 + (r.x1 - r.x0) * u(rng);
    const double y = f.box.ly * u(rng);
    const double z = r.z0 + 0.5 * d + (r.z1 - r.z0 - d) * u(rng);
    bool free = true;
    for (std::size_t j = 0; j < f.size() && free; ++j) {
      double dx = x - f.x[j], dy = y - f.y[j];
      const double dz = z - f.z[j];
      f.box.minimum_image(dx, dy);
      free = dx * dx + dy * dy + dz * dz >= gap * gap;
    }
    if (!free) continue;
    f.x.push_back(Box::wrap(x, f.box.lx));
    f.y.push_back(y);
    f.z.push_back(z);
    ++placed;
  }
}

// Gaussian displacements of width sigma, as thermal motion would make.
inline void jitter(Frame& f, double sigma, std::mt19937_64& rng) {
  std::normal_distribution<double> g(0, sigma);
  for (std::size_t i = 0; i < f.size(); ++i) {
    f.x[i] = Box::wrap(f.x[i] + g(rng), f.box.lx);
    f.y[i] = Box::wrap(f.y[i] + g(rng), f.box.ly);
    f.z[i] = std::clamp(f.z[i] + g(rng), f.box.zlo + 0.5 * f.diameter, f.box.zhi - 0.5 * f.diameter);
  }
}

// A crystal plug: `lattice` (whole cells in y, `cells_x` in x from x = 0)
// touching both walls, in a box of length lx.
inline Frame crystal_plug(Frame lattice, double lx) {
  const double d = lattice.diameter;
  const auto [zmin, zmax] = std::minmax_element(lattice.z.begin(), lattice.z.end());
  lattice.box.zlo = *zmin - 0.5 * d;
  lattice.box.zhi = *zmax + 0.5 * d;
  lattice.box.lx = lx;
  return lattice;
}

// A fluid's particles touch only in passing, but a minimised packing below
// phi_J keeps a contact network (Z within 1.01 d of 2-3, where a liquid at
// phi ~ 0.45 has ~0.5). Stretching the box and every position by s about
// the bottom wall opens each contact to a gap of (s - 1) d: built at
// phi s^3 in a box of 1/s the size, the result fills the box at phi with
// the structure of a dense random fluid and no contact.
inline void expand(Frame& f, double s) {
  for (std::size_t i = 0; i < f.size(); ++i) {
    f.x[i] *= s;
    f.y[i] *= s;
    f.z[i] = f.box.zlo + (f.z[i] - f.box.zlo) * s;
  }
  f.box.lx *= s;
  f.box.ly *= s;
  f.box.zhi = f.box.zlo + (f.box.zhi - f.box.zlo) * s;
}

// Two density peaks running towards each other across the gap and through
// each other (thesis 3.2), uniform in x and y, over a uniform background;
// `moving` false: the same peaks at rest. 1200 particles in a 40 d x 10 d x
// 18.5 d box, eight frames, no two centres closer than 1.02 d (a
// non-cohesive wave has no contacts to speak of).
inline std::vector<Frame> wave_frames(bool moving) {
  std::vector<Frame> frames;
  std::mt19937_64 rng(6);
  std::uniform_real_distribution<double> u(0, 1);
  const double d = 70e-6, L = 18.5 * d;
  for (int k = 0; k < 8; ++k) {
    Frame f;
    f.diameter = d;
    f.box = {40 * d, 10 * d, 0, L};
    const double s = moving ? k / 8.0 : 0;
    const double c[3] = {L * (0.2 + 0.6 * s), L * (0.8 - 0.6 * s), -1};
    std::normal_distribution<double> g(0, 0.05 * L);
    for (int i = 0; i < 1200;) {
      const double x = f.box.lx * u(rng), y = f.box.ly * u(rng);
      const double z = std::clamp(c[i % 3] < 0 ? L * u(rng) : c[i % 3] + g(rng), 0.5 * d, L - 0.5 * d);
      bool free = true;
      for (std::size_t j = 0; j < f.size() && free; ++j) {
        double dx = x - f.x[j], dy = y - f.y[j];
        const double dz = z - f.z[j];
        f.box.minimum_image(dx, dy);
        free = dx * dx + dy * dy + dz * dz >= 1.02 * 1.02 * d * d;
      }
      if (!free) continue;
      f.x.push_back(x);
      f.y.push_back(y);
      f.z.push_back(z);
      ++i;
    }
    frames.push_back(f);
  }
  return frames;
}

}  // namespace granvdw::packing
