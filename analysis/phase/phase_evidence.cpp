#include "phase/phase_evidence.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "granvdw/error.hpp"

namespace granvdw {
namespace {

constexpr double kMaxCount = kCountBins - 0.5;
// The q6 reference values of hcp and fcc (thesis table 2.2).
constexpr double kHcpQ6 = 0.485, kFccQ6 = 0.575;

double ratio(std::uint64_t a, std::uint64_t b) { return b ? static_cast<double>(a) / static_cast<double>(b) : NAN; }

std::size_t bins_along(double length, double d, std::size_t at_least) {
  return std::max(at_least, static_cast<std::size_t>(std::lround(length / d)));
}

// Clusters of two or more particles: their number and the largest size.
std::pair<std::size_t, std::size_t> proper_clusters(const SolidClusters& c) {
  std::size_t count = 0;
  for (std::size_t s : c.sizes()) count += s >= 2;
  return {count, c.largest() >= 2 ? c.largest() : 0};
}

}  // namespace

Q6Peak q6_peak(const Histogram& h, double reference, double window) {
  Q6Peak p;
  p.reference = reference;
  const auto& c = h.counts().bins;
  const std::vector<double> centre = h.centers();
  std::uint64_t total = h.counts().in_range() + h.counts().underflow + h.counts().overflow, in = 0, flank = 0;
  std::size_t in_bins = 0, flank_bins = 0;
  const double tol = 1e-9;
  for (std::size_t b = 0; b < c.size(); ++b) {
    const double off = std::fabs(centre[b] - reference);
    if (off <= window + tol) {
      in += c[b];
      ++in_bins;
    } else if (off >= 2 * window - tol && off <= 4 * window + tol) {
      flank += c[b];
      ++flank_bins;
    }
  }
  if (total == 0 || in_bins == 0) return p;
  p.weight = static_cast<double>(in) / static_cast<double>(total);
  const double peak = static_cast<double>(in) / static_cast<double>(in_bins);
  const double side = flank_bins ? static_cast<double>(flank) / static_cast<double>(flank_bins) : 0;
  p.sharpness = peak > 0 ? 1 - side / peak : 0;
  return p;
}

PhaseEvidence::PhaseEvidence(const PhaseThresholds& t)
    : t_(t),
      phi_loc_(0, 1, 100),
      q6_(0, 1, 50),
      q6_dense_(0, 1, 100),
      z_(-0.5, kMaxCount, kCountBins),
      xi_(-0.5, kMaxCount, kCountBins),
      shell_(t.rdf_max, t.rdf_min_search) {}

void PhaseEvidence::reset() {
  phi_loc_.reset();
  q6_.reset();
  q6_dense_.reset();
  z_.reset();
  xi_.reset();
  x_profile_.reset();
  z_frame_.reset();
  shell_.reset();
  plug_.reset();
  frames_ = particles_ = 0;
  gas_ = isolated_ = free_ = dense_ = crystalline_ = fcc_ = z12_ = 0;
  z_sum_ = z_gas_sum_ = z_dense_sum_ = 0;
  largest_aggregate_sum_ = largest_solid_sum_ = solid_count_sum_ = 0;
  largest_xi12_sum_ = xi12_count_sum_ = 0;
  gas_volume_ = open_volume_ = 0;
  z_counts_.clear();
  z_squares_.clear();
  two_peak_frames_ = 0;
}

void PhaseEvidence::accumulate(const Frame& frame, const FrameAnalysis& analysis) {
  const std::size_t n = frame.size();
  const std::string where = "phase evidence, frame step " + std::to_string(frame.step);
  if (analysis.size() != n) fail(where, "the frame analysis belongs to another frame");
  if (n == 0) fail(where, "the frame holds no particles");
  if (frames_ > 0 && n != particles_) fail(where, "the number of particles changed between frames");
  if (!x_profile_) {
    x_profile_.emplace(ProfileAxis::x, bins_along(frame.box.lx, frame.diameter, 16));
    z_frame_.emplace(ProfileAxis::z, bins_along(frame.box.lz(), frame.diameter, 8));
  }
  x_profile_->accumulate(frame);
  accumulate_z_profile(frame);

  // Aggregates are the solid clusters of a mask that admits everyone.
  mask_.assign(n, 1);
  aggregates_.compute(mask_, analysis.neighbors());
  const auto ids = aggregates_.ids();
  const auto sizes = aggregates_.sizes();
  const auto agg_min = static_cast<std::size_t>(t_.aggregate_min);
  const std::vector<double>& phi = analysis.voronoi().phi_loc();
  const std::vector<double>& volume = analysis.voronoi().volume();
  const auto z = analysis.coordination();
  const auto q6 = analysis.order().ql(6);
  const auto xi = analysis.connection().xi();
  const auto solid = analysis.connection().solid();
  const double particle_volume = std::numbers::pi / 6 * std::pow(frame.diameter, 3);
  dense_mask_.assign(n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    const auto zi = static_cast<std::uint64_t>(z[i]);
    z_sum_ += zi;
    if (sizes[static_cast<std::size_t>(ids[i])] < agg_min) {
      ++gas_;
      z_gas_sum_ += zi;
    }
    if (z[i] == 0) ++isolated_;
    if (in_dense_part(phi[i], t_.phi_dense)) {
      dense_mask_[i] = 1;
      ++dense_;
      z_dense_sum_ += zi;
      if (z[i] >= t_.z_crystal) ++z12_;
      q6_dense_.add(q6[i]);
      if (solid[i]) {
        ++crystalline_;
        if (q6[i] >= t_.q6_fcc_hcp) ++fcc_;
      }
    } else {
      open_volume_ += volume[i];
      if (z[i] == 0) {
        gas_volume_ += particle_volume;
        ++free_;
      }
    }
    z_.add(static_cast<double>(z[i]));
    xi_.add(static_cast<double>(xi[i]));
  }
  phi_loc_.add(phi);
  q6_.add(q6);
  phi_loc_.end_frame();
  q6_.end_frame();
  q6_dense_.end_frame();
  z_.end_frame();
  xi_.end_frame();
  largest_aggregate_sum_ += aggregates_.largest();

  const auto [solid_count, solid_largest] = proper_clusters(analysis.clusters());
  solid_count_sum_ += solid_count;
  largest_solid_sum_ += solid_largest;
  for (std::size_t i = 0; i < n; ++i) mask_[i] = xi[i] >= 12;
  xi12_.compute(mask_, analysis.neighbors());
  const auto [xi12_count, xi12_largest] = proper_clusters(xi12_);
  xi12_count_sum_ += xi12_count;
  largest_xi12_sum_ += xi12_largest;

  shell_.accumulate(frame, dense_mask_);
  plug_.add(frame, dense_mask_);
  particles_ = n;
  ++frames_;
}

void PhaseEvidence::accumulate_z_profile(const Frame& frame) {
  z_frame_->compute(frame);
  const std::vector<std::uint64_t>& c = z_frame_->counts();
  const std::size_t nb = c.size();
  if (z_counts_.empty()) {
    z_counts_.assign(nb, 0);
    z_squares_.assign(nb, 0);
  }
  for (std::size_t b = 0; b < nb; ++b) {
    z_counts_[b] += c[b];
    z_squares_[b] += c[b] * c[b];
  }
  // Peaks: runs of bins whose 3-bin average (2 at the walls) stands above
  // wave_peak times the mean count.
  std::uint64_t total = 0;
  for (auto v : c) total += v;
  bool inside = false;
  int peaks = 0;
  for (std::size_t b = 0; b < nb; ++b) {
    const std::size_t lo = b ? b - 1 : 0, hi = std::min(nb - 1, b + 1);
    std::uint64_t s = 0;
    for (std::size_t k = lo; k <= hi; ++k) s += c[k];
    const double smoothed = static_cast<double>(s) / static_cast<double>(hi - lo + 1);
    const bool above = smoothed > t_.wave_peak * static_cast<double>(total) / static_cast<double>(nb);
    if (above && !inside) ++peaks;
    inside = above;
  }
  if (peaks >= 2) ++two_peak_frames_;
}

Evidence PhaseEvidence::evidence() const {
  Evidence e;
  e.frames = frames_;
  e.particles = particles_;
  if (frames_ == 0) return e;
  const std::uint64_t all = static_cast<std::uint64_t>(particles_) * frames_;
  const double f = static_cast<double>(frames_);
  e.isolated_fraction = ratio(isolated_, all);
  e.gas_phi = open_volume_ > 0 ? gas_volume_ / open_volume_ : 0;
  e.free_fraction = ratio(free_, all);
  e.gas_fraction = ratio(gas_, all);
  e.dense_fraction = ratio(dense_, all);
  e.phi_pmax = phi_loc_.highest_peak(t_.phi_dense, 1).value_or(NAN);
  e.phi_pmax_all = phi_loc_.highest_peak(0, 1).value_or(NAN);
  e.z_gas = ratio(z_gas_sum_, gas_);
  e.z_dense = ratio(z_dense_sum_, dense_);
  e.z_mean = ratio(z_sum_, all);
  e.z12_fraction = ratio(z12_, dense_);
  e.q6_hcp = q6_peak(q6_dense_, kHcpQ6, t_.q6_peak_window);
  e.q6_fcc = q6_peak(q6_dense_, kFccQ6, t_.q6_peak_window);
  for (const Q6Peak& p : {e.q6_hcp, e.q6_fcc})
    if (p.weight >= t_.q6_peak_weight_min) e.q6_sharpness = std::max(e.q6_sharpness, p.sharpness);
  e.crystalline_fraction = ratio(crystalline_, dense_);
  e.fcc_fraction = ratio(fcc_, crystalline_);
  e.hcp_fraction = crystalline_ ? 1 - e.fcc_fraction : NAN;
  e.solid_clusters = static_cast<double>(solid_count_sum_) / f;
  e.largest_solid_cluster = static_cast<double>(largest_solid_sum_) / f;
  e.xi12_clusters = static_cast<double>(xi12_count_sum_) / f;
  e.largest_xi12_cluster = static_cast<double>(largest_xi12_sum_) / f;
  e.largest_aggregate = static_cast<double>(largest_aggregate_sum_) / f / static_cast<double>(particles_);
  e.shell = shell_.result();
  e.z_shell_width = e.shell.g_min < t_.shell_g_max ? e.shell.z_width : 0;

  const std::vector<double> a = x_profile_->amplitudes();
  const std::size_t kmax = std::min(a.size() - 1, static_cast<std::size_t>(t_.profile_modes));
  for (std::size_t k = 1; k <= kmax; ++k)
    if (a[k] > e.x_amplitude) {
      e.x_amplitude = a[k];
      e.x_mode = static_cast<int>(k);
    }
  e.x_noise = std::sqrt(std::numbers::pi / (4.0 * static_cast<double>(particles_)));

  // Variance of each bin's count between frames beyond its Poisson part.
  double excess = 0, squares = 0;
  for (std::size_t b = 0; b < z_counts_.size(); ++b) {
    const double m = static_cast<double>(z_counts_[b]) / f;
    excess += static_cast<double>(z_squares_[b]) / f - m * m - m;
    squares += m * m;
  }
  e.wave_amplitude = frames_ > 1 && squares > 0 ? std::sqrt(std::max(0.0, excess) / squares) : 0;
  e.two_peak_frames = static_cast<double>(two_peak_frames_) / f;
  e.plug = plug_.result(t_.swing_min, t_.swings_min, t_.plug_concentration_min);
  return e;
}

}  // namespace granvdw
