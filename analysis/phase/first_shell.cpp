#include "phase/first_shell.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "granvdw/error.hpp"

namespace granvdw {
namespace {

constexpr int kSmooth = 2;  // half-width of the running mean, bins

std::vector<double> running_mean(const std::vector<double>& v) {
  const auto n = static_cast<long>(v.size());
  std::vector<double> out(v.size());
  for (long i = 0; i < n; ++i) {
    const long lo = std::max(0L, i - kSmooth), hi = std::min(n - 1, i + kSmooth);
    double s = 0;
    for (long k = lo; k <= hi; ++k) s += v[static_cast<std::size_t>(k)];
    out[static_cast<std::size_t>(i)] = s / static_cast<double>(hi - lo + 1);
  }
  return out;
}

// Relative Poisson error of a running mean of g: 1 / sqrt(pairs in its bins).
double relative_error(const std::vector<std::uint64_t>& pairs, std::size_t i) {
  const auto n = static_cast<long>(pairs.size()), c = static_cast<long>(i);
  std::uint64_t s = 0;
  for (long k = std::max(0L, c - kSmooth); k <= std::min(n - 1, c + kSmooth); ++k)
    s += pairs[static_cast<std::size_t>(k)];
  return s ? 1 / std::sqrt(static_cast<double>(s)) : 1;
}

}  // namespace

FirstShell::FirstShell(double r_max, double search, double bin) : r_max_(r_max), search_(search), bin_(bin) {
  if (!(bin > 0 && search > 1.2 && r_max > search))
    fail("first shell", "needs 0 < bin and 1.2 d < search range < g(r) range");
}

void FirstShell::reset() {
  rdf_.reset();
  too_small_ = false;
  z_sum_.clear();
  z2_sum_.clear();
  z_dense_sum_.clear();
  particles_ = dense_ = 0;
  frames_ = 0;
}

void FirstShell::accumulate(const Frame& f, std::span<const std::uint8_t> dense) {
  const std::size_t n = f.size();
  if (dense.size() != n) fail("first shell, frame step " + std::to_string(f.step), "dense mask of another frame");
  if (too_small_) return;
  if (!rdf_) {
    d_ = f.diameter;
    // RadialDistribution needs r_max <= (zhi - zlo) - d and below half of lx, ly.
    const double r = std::min({r_max_ * d_, f.box.lz() - d_, 0.5 * std::min(f.box.lx, f.box.ly) * (1 - 1e-9)});
    if (!(r > (search_ + 0.2) * d_)) {
      too_small_ = true;
      return;
    }
    rdf_.emplace(r, static_cast<std::size_t>(std::floor(r / (bin_ * d_))));
    const std::size_t edges = static_cast<std::size_t>(std::ceil(search_ / bin_)) + 2;
    z_sum_.assign(edges, 0);
    z2_sum_.assign(edges, 0);
    z_dense_sum_.assign(edges, 0);
  }
  rdf_->accumulate(f);
  const std::size_t edges = z_sum_.size();
  const double dr = rdf_->r_max() / static_cast<double>(rdf_->pair_counts().size());
  build_neighbor_list(f.x, f.y, f.z, f.box, dr * static_cast<double>(edges - 1), neighbors_);
  local_.assign(edges, 0);
  for (std::size_t i = 0; i < n; ++i) {
    std::fill(local_.begin(), local_.end(), 0);
    for (std::uint32_t j : neighbors_.of(i)) {
      double dx = f.x[j] - f.x[i], dy = f.y[j] - f.y[i];
      const double dz = f.z[j] - f.z[i];
      f.box.minimum_image(dx, dy);
      // Counted at every edge above r: edge k holds r < k dr.
      const auto k = static_cast<std::size_t>(std::floor(std::sqrt(dx * dx + dy * dy + dz * dz) / dr)) + 1;
      if (k < edges) ++local_[k];
    }
    std::uint32_t z = 0;
    for (std::size_t k = 0; k < edges; ++k) {
      z += local_[k];
      z_sum_[k] += z;
      z2_sum_[k] += static_cast<double>(z) * z;
      if (dense[i]) z_dense_sum_[k] += z;
    }
    if (dense[i]) ++dense_;
  }
  particles_ += n;
  ++frames_;
}

std::vector<double> FirstShell::r() const {
  std::vector<double> r;
  if (rdf_)
    for (double x : rdf_->r()) r.push_back(x / d_);
  return r;
}

std::vector<double> FirstShell::g() const { return rdf_ ? rdf_->g() : std::vector<double>{}; }

FirstShellResult FirstShell::result() const {
  FirstShellResult out;
  if (!rdf_ || frames_ == 0) return out;
  const std::vector<double> g = running_mean(rdf_->g());
  const std::vector<std::uint64_t>& pairs = rdf_->pair_counts();
  const std::size_t nb = g.size();
  // In diameters; r_max was cut into whole bins of at least bin_.
  const double width = rdf_->r_max() / d_ / static_cast<double>(nb);
  const auto bin_at = [&](double r) { return std::min(nb - 1, static_cast<std::size_t>(std::floor(r / width))); };
  std::size_t peak = bin_at(0.9);
  for (std::size_t b = peak; b <= bin_at(1.2); ++b)
    if (g[b] > g[peak]) peak = b;
  std::size_t lowest = peak + 1;
  const std::size_t last = std::min(bin_at(search_), z_sum_.size() - 2);
  for (std::size_t b = peak + 1; b <= last; ++b)
    if (g[b] < g[lowest]) lowest = b;
  // The first bin that comes within three counting errors of the lowest
  // value: a crystal's gap holds a few gas pairs whose noise would otherwise
  // put the minimum anywhere in it, or in a later gap between shells.
  const double near = g[lowest] * (1 + 3 * relative_error(pairs, lowest));
  std::size_t low = lowest;
  for (std::size_t b = peak + 1; b <= lowest; ++b)
    if (g[b] <= near) {
      low = b;
      break;
    }
  out.r_peak = (static_cast<double>(peak) + 0.5) * width;
  out.r_min = static_cast<double>(low + 1) * width;
  out.g_min = g[low];
  double best = -INFINITY;
  for (std::size_t b = low + 1; b + 1 < nb; ++b) {
    if (!(g[b] >= g[b - 1] && g[b] > g[b + 1])) continue;
    const double rise = g[b] - g[low];
    const double error = std::hypot(g[b] * relative_error(pairs, b), g[low] * relative_error(pairs, low));
    best = std::max(best, rise - 2 * error);
  }
  out.second_peak = std::isfinite(best) ? best : 0;
  const std::size_t k = low + 1;  // the edge at r_min
  const double np = static_cast<double>(particles_);
  out.z_mean = z_sum_[k] / np;
  out.z_width = std::sqrt(std::max(0.0, z2_sum_[k] / np - out.z_mean * out.z_mean));
  out.z_dense = dense_ ? z_dense_sum_[k] / static_cast<double>(dense_) : NAN;
  return out;
}

}  // namespace granvdw
