#include "density/rdf.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "granvdw/error.hpp"
#include "granvdw/neighbor_list.hpp"

namespace granvdw {
namespace {

// Volume of the shell r1 <= r < r2 weighted by the fraction of it inside a
// slab of thickness h, averaged over centres uniform in the slab.
//
// A centre at height u in [0, h] sees the zone of its sphere between the
// planes 0 and h; a spherical zone's area is 2 pi r times its height
// (Archimedes), so the fraction inside is
//   (min(u + r, h) - max(u - r, 0)) / (2 r).
// For r <= h, integrating over u gives
//   int min(u + r, h) du = (h^2 - r^2)/2 + r h,  int max(u - r, 0) du = (h - r)^2/2,
// whose difference is 2 r h - r^2; dividing by 2 r h, the mean fraction is
// 1 - r/(2h). The shell weight is then int 4 pi r^2 (1 - r/(2h)) dr.
double slab_shell_volume(double r1, double r2, double h) {
  return 4 * std::numbers::pi *
         ((r2 * r2 * r2 - r1 * r1 * r1) / 3 - (r2 * r2 * r2 * r2 - r1 * r1 * r1 * r1) / (8 * h));
}

}  // namespace

RadialDistribution::RadialDistribution(double r_max, std::size_t nbins)
    : r_max_(r_max), dr_(r_max / static_cast<double>(nbins)),
      pairs_(nbins, 0), ideal_pairs_(nbins, 0.0) {
  if (!(r_max > 0) || !std::isfinite(r_max)) fail("g(r)", "r_max must be positive");
  if (nbins == 0) fail("g(r)", "the number of bins must be positive");
}

void RadialDistribution::reset() {
  std::fill(pairs_.begin(), pairs_.end(), 0);
  std::fill(ideal_pairs_.begin(), ideal_pairs_.end(), 0.0);
  frames_ = 0;
}

void RadialDistribution::compute(const Frame& frame) {
  reset();
  accumulate(frame);
}

void RadialDistribution::accumulate(const Frame& frame) {
  const Box& box = frame.box;
  const double h = box.lz() - frame.diameter;
  const std::string where = "g(r), frame at step " + std::to_string(frame.step);
  if (!(r_max_ < 0.5 * std::min(box.lx, box.ly)))
    fail(where, "r_max must stay below half of the periodic edges lx, ly");
  if (!(r_max_ <= h))
    fail(where, "r_max must not exceed the accessible slab thickness (zhi - zlo) - d");

  const std::size_t n = frame.size(), nbins = pairs_.size();
  CellGrid grid;
  grid.build(frame.x, frame.y, frame.z, box, r_max_);
  const double r2max = r_max_ * r_max_;

  // Integer counts: merging the threads' histograms is exact in any order.
#pragma omp parallel
  {
    std::vector<std::uint64_t> local(nbins, 0);
#pragma omp for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
      std::size_t cells[27];
      const int nc = grid.neighbor_cells(grid.cell_of(i), cells);
      for (int k = 0; k < nc; ++k)
        for (std::uint32_t j : grid.particles(cells[k])) {
          if (j <= i) continue;
          double dx = frame.x[j] - frame.x[i], dy = frame.y[j] - frame.y[i];
          const double dz = frame.z[j] - frame.z[i];
          box.minimum_image(dx, dy);
          const double r2 = dx * dx + dy * dy + dz * dz;
          if (r2 >= r2max) continue;
          const auto b = static_cast<std::size_t>(std::sqrt(r2) / dr_);
          ++local[std::min(b, nbins - 1)];
        }
    }
#pragma omp critical(granvdw_rdf_merge)
    for (std::size_t b = 0; b < nbins; ++b) pairs_[b] += local[b];
  }

  // Each of the n (n - 1) / 2 pairs of a uniform gas falls in a bin with
  // probability (slab shell volume) / (accessible volume).
  const double npairs = n > 1 ? 0.5 * static_cast<double>(n) * static_cast<double>(n - 1) : 0.0;
  const double pair_density = npairs / (box.lx * box.ly * h);
  for (std::size_t b = 0; b < nbins; ++b)
    ideal_pairs_[b] += pair_density * slab_shell_volume(static_cast<double>(b) * dr_,
                                                        static_cast<double>(b + 1) * dr_, h);
  ++frames_;
}

std::vector<double> RadialDistribution::r() const {
  std::vector<double> r(pairs_.size());
  for (std::size_t b = 0; b < r.size(); ++b) r[b] = (static_cast<double>(b) + 0.5) * dr_;
  return r;
}

std::vector<double> RadialDistribution::g() const {
  std::vector<double> g(pairs_.size(), 0.0);
  for (std::size_t b = 0; b < g.size(); ++b)
    if (ideal_pairs_[b] > 0) g[b] = static_cast<double>(pairs_[b]) / ideal_pairs_[b];
  return g;
}

}  // namespace granvdw
