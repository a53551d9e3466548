#include "init.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <optional>
#include <sstream>

#include "granvdw/error.hpp"
#include "granvdw/h5md_reader.hpp"
#include "granvdw/log.hpp"
#include "granvdw/neighbor_list.hpp"

namespace granvdw {
namespace {

// Hash grid of cell edge d for overlap tests during placement.
class PlacementGrid {
 public:
  PlacementGrid(const Params& p) : d_(p.particles.d), lx_(p.slab.lx), ly_(p.slab.ly) {
    nx_ = std::max(1, static_cast<int>(p.slab.lx / p.particles.d));
    ny_ = std::max(1, static_cast<int>(p.slab.ly / p.particles.d));
    nz_ = std::max(1, static_cast<int>(p.slab.L / p.particles.d) + 2);
    cells_.resize(static_cast<std::size_t>(nx_) * ny_ * nz_);
  }
  void add(const State& s, std::size_t i) { cells_[cell(s.x[i], s.y[i], s.z[i])].push_back(i); }
  bool free(const State& s, double x, double y, double z) const { return !within(s, x, y, z, d_); }
  // A particle added so far whose centre lies closer than r <= d to (x, y, z).
  std::optional<std::size_t> within(const State& s, double x, double y, double z, double r) const {
    const int cx = ix(x), cy = iy(y), cz = iz(z);
    for (int a = -1; a <= 1; ++a)
      for (int b = -1; b <= 1; ++b)
        for (int c = -1; c <= 1; ++c) {
          const int kz = cz + c;
          if (kz < 0 || kz >= nz_) continue;
          const std::size_t k = (static_cast<std::size_t>(kz) * ny_ + (cy + b + ny_) % ny_) * nx_ + (cx + a + nx_) % nx_;
          for (std::size_t j : cells_[k]) {
            double dx = s.x[j] - x, dy = s.y[j] - y;
            const double dz = s.z[j] - z;
            Box{lx_, ly_, 0, 0}.minimum_image(dx, dy);
            if (dx * dx + dy * dy + dz * dz < r * r) return j;
          }
        }
    return std::nullopt;
  }

 private:
  int ix(double x) const { return std::min(nx_ - 1, static_cast<int>(x / lx_ * nx_)); }
  int iy(double y) const { return std::min(ny_ - 1, static_cast<int>(y / ly_ * ny_)); }
  int iz(double z) const { return std::clamp(static_cast<int>(z / d_), 0, nz_ - 1); }
  std::size_t cell(double x, double y, double z) const {
    return (static_cast<std::size_t>(iz(z)) * ny_ + iy(y)) * nx_ + ix(x);
  }
  double d_, lx_, ly_;
  int nx_, ny_, nz_;
  std::vector<std::vector<std::size_t>> cells_;
};

// Bytes a run of n particles in this box needs at the least: about 400 per
// particle (state, Verlet list, force terms; 490 measured at phi = 0.16) and
// 24 per d^3 of box for the placement grid.
double bytes_needed(const Params& p, double n) {
  const double d = p.particles.d;
  return 400 * n + 24 * (p.slab.lx / d) * (p.slab.ly / d) * (p.slab.L / d + 2);
}

// Memory this process may still take: MemAvailable, or less where a cgroup
// limits it; infinity where neither can be read.
double memory_available() {
  double avail = std::numeric_limits<double>::infinity();
  std::ifstream meminfo("/proc/meminfo");
  for (std::string key; meminfo >> key;) {
    double kb = 0;
    if (key == "MemAvailable:" && meminfo >> kb) avail = kb * 1024;
    meminfo.ignore(std::numeric_limits<std::streamsize>::max(), '\n');
  }
  std::ifstream max("/sys/fs/cgroup/memory.max"), current("/sys/fs/cgroup/memory.current");
  double limit = 0, used = 0;
  if (max >> limit && current >> used) avail = std::min(avail, limit - used);  // "max": no limit
  return avail;
}

// Refuses a run that cannot fit before allocating it (std::bad_alloc, or the
// OOM killer, would say nothing of which key to change).
void check_memory(const Params& p, double n, const std::string& where) {
  const double need = bytes_needed(p, n), have = memory_available();
  if (need <= have) return;
  const double d = p.particles.d;
  char why[320];
  std::snprintf(why, sizeof why,
                "N = %.4g particles in a %g x %g x %g d box need about %.3g GiB; %.3g GiB of memory is available",
                n, p.slab.lx / d, p.slab.ly / d, p.slab.L / d, need / (1 << 30), have / (1 << 30));
  fail(where, why);
}

// A start with spheres nearly on top of each other is no physical state: the
// contact force k (d - r) would fling them apart faster than any step resolves.
void check_separations(const State& s, const Params& p, const std::string& where) {
  constexpr double kMinSeparation = 0.5;  // d
  PlacementGrid grid(p);
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (auto j = grid.within(s, s.x[i], s.y[i], s.z[i], kMinSeparation * p.particles.d)) {
      double dx = s.x[i] - s.x[*j], dy = s.y[i] - s.y[*j];
      const double dz = s.z[i] - s.z[*j];
      Box{p.slab.lx, p.slab.ly, 0, 0}.minimum_image(dx, dy);
      char why[200];
      std::snprintf(why, sizeof why, "particles %zu and %zu are %.3g d apart; a start needs at least %g d", *j, i,
                    std::sqrt(dx * dx + dy * dy + dz * dz) / p.particles.d, kMinSeparation);
      fail(where, why);
    }
    grid.add(s, i);
  }
}

State from_file(const Config& c, const Params& p, std::mt19937_64& rng, std::string& what) {
  const H5mdReader r(c.init.from);
  for (const auto& w : r.warnings()) log::warn(w);
  const std::int64_t nf = static_cast<std::int64_t>(r.n_frames());
  const std::int64_t f = c.init.frame < 0 ? nf + c.init.frame : c.init.frame;
  if (nf == 0 || f < 0 || f >= nf)
    fail("init.frame", "frame " + std::to_string(c.init.frame) + " does not exist in " + c.init.from + " (" +
                           std::to_string(nf) + " frames)");
  const Box b = r.box(static_cast<std::size_t>(f));
  auto close = [](double a, double bb) { return std::fabs(a - bb) <= 1e-6 * std::fabs(bb); };
  const double d = p.particles.d;
  if (!close(b.lx, p.slab.lx) || !close(b.ly, p.slab.ly))
    fail("init.from", c.init.from + " has a box of " + std::to_string(b.lx / d) + " d x " +
                          std::to_string(b.ly / d) + " d, the configuration " + std::to_string(p.slab.lx / d) +
                          " d x " + std::to_string(p.slab.ly / d) + " d");
  const std::string where = "init.from: " + c.init.from + " frame " + std::to_string(f);
  if (r.n_particles() == 0) fail(where, "holds no particles");
  check_memory(p, static_cast<double>(r.n_particles()), where);
  State s;
  s.resize(r.n_particles());
  r.positions(static_cast<std::size_t>(f), s.x, s.y, s.z);
  // Keep each particle's distance from the bottom wall: the run starts with
  // the wall at z = 0.
  for (auto& z : s.z) z -= b.zlo;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (!(s.z[i] >= 0 && s.z[i] <= p.slab.L))
      fail(where, "particle " + std::to_string(i) + " lies outside the wall gap of this configuration");
  }
  check_separations(s, p, where);
  if (r.has_velocities()) {
    r.velocities(static_cast<std::size_t>(f), s.vx, s.vy, s.vz);
    for (std::size_t i = 0; i < s.size(); ++i)
      if (!std::isfinite(s.vx[i]) || !std::isfinite(s.vy[i]) || !std::isfinite(s.vz[i]))
        fail(where, "particle " + std::to_string(i) + " has a non-finite velocity");
  } else {
    random_velocities(s, c.init.speed.value_or(p.drive.amplitude * p.drive.omega), rng);
  }
  what = "frame " + std::to_string(f) + " (step " + std::to_string(r.step(static_cast<std::size_t>(f))) +
         ") of " + c.init.from + (r.has_velocities() ? "" : ", random velocities");
  return s;
}

}  // namespace

void random_velocities(State& s, double speed, std::mt19937_64& rng) {
  std::normal_distribution<double> gauss(0.0, 1.0);
  for (std::size_t i = 0; i < s.size(); ++i) {
    double a, b, c, r2;
    do {
      a = gauss(rng);
      b = gauss(rng);
      c = gauss(rng);
      r2 = a * a + b * b + c * c;
    } while (r2 < 1e-12);
    const double f = speed / std::sqrt(r2);
    s.vx[i] = a * f;
    s.vy[i] = b * f;
    s.vz[i] = c * f;
  }
}

void place_random(State& s, std::size_t first, std::size_t n, double x0, double x1, const Params& p,
                  std::mt19937_64& rng) {
  PlacementGrid grid(p);
  for (std::size_t j = 0; j < first; ++j) grid.add(s, j);
  const double r = 0.5 * p.particles.d;
  std::uniform_real_distribution<double> ux(x0, x1), uy(0, p.slab.ly), uz(r, p.slab.L - r);
  const std::size_t max_tries = 2000 + 200 * n;
  std::size_t tries = 0;
  for (std::size_t i = first; i < first + n; ++i) {
    for (;;) {
      if (++tries > max_tries)
        fail("system", "could not place " + std::to_string(n) + " non-overlapping spheres at random (placed " +
                           std::to_string(i - first) + "); lower the filling fraction or use init.mode = \"crystal\"");
      const double x = Box::wrap(ux(rng), p.slab.lx), y = uy(rng), z = uz(rng);
      if (grid.free(s, x, y, z)) {
        s.x[i] = x;
        s.y[i] = y;
        s.z[i] = z;
        grid.add(s, i);
        break;
      }
    }
  }
}

double place_crystal(State& s, std::size_t count, Lattice lattice, const Params& p) {
  // Triangular layers parallel to the walls with their rows along the
  // periodic y: a spacing a = ly / round-down(ly / d) fits y exactly and
  // equals d in the thesis box; rows follow along x at a sqrt(3)/2, layers at
  // a sqrt(2/3). B and C layers sit over the centroids of layer A's two kinds
  // of triangles, offset (1/3, 1/2) and (2/3, 0) in (row, site) units.
  const double d = p.particles.d;
  const int sites = static_cast<int>(p.slab.ly / d);
  if (sites < 3) fail("box.ly", "too small for a crystal layer");
  const double a = p.slab.ly / sites;  // >= d
  const double row = a * std::sqrt(3.0) / 2, dz = a * std::sqrt(2.0 / 3.0);
  const int layers = static_cast<int>((p.slab.L - d) / dz) + 1;
  const double z0 = 0.5 * d + 0.5 * ((p.slab.L - d) - (layers - 1) * dz);  // centred between the walls
  std::size_t placed = 0;
  double xmax = 0;
  for (int r = 0; placed < count; ++r) {
    for (int layer = 0; layer < layers && placed < count; ++layer) {
      const int shift = lattice == Lattice::fcc ? layer % 3 : layer % 2;
      const double ox = shift / 3.0, oy = shift == 1 ? 0.5 : 0.0;
      for (int site = 0; site < sites && placed < count; ++site) {
        const double x = (r + ox) * row + 0.5 * d;
        if (x > p.slab.lx - d) fail("init.crystal_fraction", "crystal does not fit in the box");
        s.x[placed] = x;
        s.y[placed] = Box::wrap((site + 0.5 * (r % 2) + oy) * a, p.slab.ly);
        s.z[placed] = z0 + layer * dz;
        xmax = std::max(xmax, x);
        ++placed;
      }
    }
  }
  return xmax + d;
}

InitialState make_initial_state(const Config& c, const Params& p) {
  InitialState out;
  std::mt19937_64 rng(c.init.seed);
  const double speed = c.init.speed.value_or(p.drive.amplitude * p.drive.omega);
  State& s = out.state;
  if (c.init.mode != InitMode::file)
    check_memory(p, static_cast<double>(p.system.n),
                 std::string("box.lx x box.ly x box.lz, ") +
                     (c.system.n_particles ? "system.n_particles" : "system.filling_fraction"));
  switch (c.init.mode) {
    case InitMode::random: {
      s.resize(static_cast<std::size_t>(p.system.n));
      place_random(s, 0, s.size(), 0, p.slab.lx, p, rng);
      random_velocities(s, speed, rng);
      out.description = "random gas, seed " + std::to_string(c.init.seed);
      break;
    }
    case InitMode::crystal: {
      s.resize(static_cast<std::size_t>(p.system.n));
      const auto nc = static_cast<std::size_t>(std::llround(c.init.crystal_fraction * p.system.n));
      const double extent = place_crystal(s, nc, c.init.lattice, p);
      place_random(s, nc, s.size() - nc, extent, p.slab.lx, p, rng);
      random_velocities(s, speed, rng);
      for (std::size_t i = 0; i < nc; ++i) s.vx[i] = s.vy[i] = s.vz[i] = 0;  // the crystal starts at rest
      out.description = std::to_string(nc) + "-particle " + to_string(c.init.lattice) + " slab plus gas, seed " +
                        std::to_string(c.init.seed);
      break;
    }
    case InitMode::file: {
      s = from_file(c, p, rng, out.description);
      break;
    }
  }
  std::ostringstream rs;
  rs << rng;
  out.rng_state = rs.str();
  return out;
}

}  // namespace granvdw
