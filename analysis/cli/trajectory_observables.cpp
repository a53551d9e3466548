#include "trajectory_observables.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "granvdw/error.hpp"
#include "phase/phase_thresholds.hpp"

namespace granvdw {
namespace {

// The dense mode of the phi_loc distribution: the phase classifier's
// definition (phase/phase_thresholds.hpp), so that both commands count the same part.
constexpr double kDense = PhaseThresholds{}.phi_dense;
// Z and xi histograms: kCountBins (phase_thresholds.hpp); more would need
// overlaps no soft contact of this model reaches (counted as overflow).

double clipped_rdf_max(const ObservableSettings& s, const Frame& f) {
  // RadialDistribution needs r_max <= (zhi - zlo) - d and r_max < lx / 2, ly / 2.
  const double r =
      std::min({s.rdf_max * f.diameter, f.box.lz() - f.diameter, 0.5 * std::min(f.box.lx, f.box.ly) * (1 - 1e-9)});
  if (!(r > 0)) fail("g(r)", "the box is too small for any g(r) range");
  return r;
}

std::size_t bins_over(double length, double width) {
  return std::max<std::size_t>(2, static_cast<std::size_t>(std::lround(length / width)));
}

double mean(std::span<const int> v) {
  long long s = 0;
  for (int x : v) s += x;
  return v.empty() ? 0.0 : static_cast<double>(s) / static_cast<double>(v.size());
}

template <class T>
std::vector<double> to_doubles(std::span<const T> v) {
  return std::vector<double>(v.begin(), v.end());
}

}  // namespace

TrajectoryObservables::TrajectoryObservables(const ObservableSettings& s, const Frame& first)
    : settings_(s),
      rdf_(clipped_rdf_max(s, first), s.rdf_bins),
      profile_x_(ProfileAxis::x, bins_over(first.box.lx, s.x_bin * first.diameter)),
      profile_z_(ProfileAxis::z, bins_over(first.box.lz(), s.z_bin * first.diameter)),
      frame_profile_x_(ProfileAxis::x, profile_x_.nbins()) {
  axes_.add("frame", "1", "index of the frame in the input file", true);
  axes_.add("step", "1", "simulation step of the frame", true);
  axes_.add("time", "s", "time of the frame");

  series_.add("wall_bottom", "m", "bottom wall plane zlo");
  series_.add("wall_top", "m", "top wall plane zhi");
  series_.add("phi", "1", "mean filling fraction N (pi/6) d^3 / (lx ly (zhi - zlo))");
  series_.add("Z_mean", "1", "mean coordination number");
  series_.add("xi_mean", "1", "mean connection number");
  for (const char* q : {"Q4", "Q6", "W4", "W6"})
    series_.add(q, "1", std::string("global ") + q + " of the bond-weighted mean q_lm of all particles");
  series_.add("Q4_solid", "1", "global Q4 over the solid-like particles (0 when there are none)");
  series_.add("Q6_solid", "1", "global Q6 over the solid-like particles (0 when there are none)");
  series_.add("solid_fraction", "1", "fraction of solid-like particles (xi >= xi_min)");
  series_.add("cluster_count", "1", "number of solid clusters", true);
  series_.add("largest_cluster", "1", "particles in the largest solid cluster (0 when none)", true);
  series_.add("dense_fraction", "1", "fraction of particles with phi_loc >= 0.3 (the dense mode)");
  series_.add("phi_pmax", "1", "peak of this frame's phi_loc distribution at >= 0.3 (NaN when empty)");
  series_.add("x_mode1", "1", "first Fourier mode |c_1| / c_0 of this frame's x profile");
  series_.add("x_dominant_mode", "1", "k >= 1 of the strongest Fourier mode of this frame's x profile", true);
  series_.add("x_dominant_amplitude", "1", "|c_k| / c_0 of that mode");
  series_.add("voronoi_residual", "1", "sum of the Voronoi volumes / (lx ly (zhi - zlo)) - 1 (round-off only)");
  series_.add("voronoi_margin", "m", "ghost margin the Voronoi tessellation needed");

  using A = const FrameAnalysis&;
  const Histogram unit_range(0, 1, s.bins), integers(-0.5, kCountBins - 0.5, kCountBins);
  distributions_ = {
      {"phi_loc",
       "1",
       "local filling fraction (pi/6) d^3 / V_voronoi",
       unit_range,
       {},
       [](A a) { return a.voronoi().phi_loc(); }},
      {"q6", "1", "Steinhardt q_6", unit_range, {}, [](A a) { return to_doubles(a.order().ql(6)); }},
      {"Z",
       "1",
       "coordination number (one bin per integer)",
       integers,
       {},
       [](A a) { return to_doubles(a.coordination()); }},
      {"xi",
       "1",
       "connection number (one bin per integer)",
       integers,
       {},
       [](A a) { return to_doubles(a.connection().xi()); }},
  };
}

const Distribution& TrajectoryObservables::distribution(const std::string& name) const {
  for (const Distribution& d : distributions_)
    if (d.name == name) return d;
  fail("observables", "no distribution " + name);
}

void TrajectoryObservables::add(std::size_t index, const Frame& frame, const FrameAnalysis& a) {
  const std::size_t n = frame.size();
  const double nd = static_cast<double>(n);
  const Box& box = frame.box;
  const auto& phi_loc = a.voronoi().phi_loc();
  const auto solid = a.connection().solid();

  axes_["frame"].values.push_back(static_cast<double>(index));
  axes_["step"].values.push_back(static_cast<double>(frame.step));
  axes_["time"].values.push_back(frame.time);

  const auto put = [this](const char* name, double v) { series_[name].values.push_back(v); };
  put("wall_bottom", box.zlo);
  put("wall_top", box.zhi);
  put("phi", nd * std::numbers::pi / 6 * std::pow(frame.diameter, 3) / box.volume());
  put("Z_mean", mean(a.coordination()));
  put("xi_mean", mean(a.connection().xi()));
  put("Q4", a.order().Ql(4));
  put("Q6", a.order().Ql(6));
  put("W4", a.order().Wl(4));
  put("W6", a.order().Wl(6));
  put("Q4_solid", a.order().global(4, solid).q);
  put("Q6_solid", a.order().global(6, solid).q);
  const auto solid_count = std::count(solid.begin(), solid.end(), std::uint8_t{1});
  put("solid_fraction", n ? static_cast<double>(solid_count) / nd : 0.0);
  put("cluster_count", static_cast<double>(a.clusters().count()));
  put("largest_cluster", static_cast<double>(a.clusters().largest()));
  const auto dense = std::count_if(phi_loc.begin(), phi_loc.end(), [](double p) { return in_dense_part(p, kDense); });
  put("dense_fraction", n ? static_cast<double>(dense) / nd : 0.0);

  Histogram this_frame(0, 1, settings_.bins);
  this_frame.add(phi_loc);
  this_frame.end_frame();
  put("phi_pmax", this_frame.highest_peak(kDense, 1).value_or(std::numeric_limits<double>::quiet_NaN()));

  frame_profile_x_.compute(frame);
  const std::vector<double> modes = frame_profile_x_.amplitudes();
  const std::size_t k = frame_profile_x_.dominant_mode();
  put("x_mode1", modes[1]);
  put("x_dominant_mode", static_cast<double>(k));
  put("x_dominant_amplitude", modes[k]);
  put("voronoi_residual", a.voronoi().total_volume() / box.volume() - 1);
  put("voronoi_margin", a.voronoi().margin());

  for (Distribution& d : distributions_) {
    d.histogram.add(d.sample(a));
    d.frames.push_back(d.histogram.frame_counts());
    d.histogram.end_frame();
  }

  rdf_.accumulate(frame);
  profile_x_.accumulate(frame);
  profile_z_.accumulate(frame);
}

std::optional<double> TrajectoryObservables::phi_pmax() const {
  return distribution("phi_loc").histogram.highest_peak(kDense, 1);
}

}  // namespace granvdw
