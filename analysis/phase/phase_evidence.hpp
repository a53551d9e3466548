#pragma once
// What a phase label rests on (physics.md section 6), pooled over the frames
// of a run's steady part: the averaged distributions of phi_loc, q6, Z and
// xi, and the numbers read off them.
//
// Parts of a frame (docs/phases.md gives the reasons):
// - gas: particles in aggregates (connected components of the neighbour
//   relation within r_c) of fewer than aggregate_min particles -- monomers,
//   dimers, the small clusters a cohesive gas forms and breaks;
// - dense part: phi_loc >= phi_dense, the dense mode of the phi_loc
//   distribution; its crystalline fraction counts the solid-like (xi >= 6)
//   particles, split into fcc (q6 >= q6_fcc_hcp) and hcp (below), the
//   thesis's reading of the q6 peaks at 0.575 and 0.485.
// Fractions and means pool all particles of all frames. A mean over an
// empty part, and phi_pmax without a dense mode, are NaN.
//
// Profiles: the x-profile amplitude is the largest frame-averaged
// |c_k| / c_0, k = 1..profile_modes (a plug makes it large); x_noise is what
// N uniform positions give, sqrt(pi / 4N). The z profile (from the bottom
// wall) gives the traveling-wave evidence: its rms fluctuation between frames
// beyond counting noise, relative to its mean, and the fraction of frames
// with two or more peaks (runs of the 3-bin smoothed profile above wave_peak
// times the mean).
#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "cluster/solid_clusters.hpp"
#include "density/histogram.hpp"
#include "density/profile.hpp"
#include "frame.hpp"
#include "phase/phase_thresholds.hpp"
#include "pipeline.hpp"

namespace granvdw {

struct Evidence {
  std::size_t frames = 0, particles = 0;  // particles per frame
  double gas_fraction = 0;
  double dense_fraction = 0;
  double phi_pmax = 0;              // highest peak of the phi_loc distribution at >= phi_dense
  double crystalline_fraction = 0;  // of the dense part
  double fcc_fraction = 0, hcp_fraction = 0;  // of the crystalline dense particles
  double z_gas = 0, z_dense = 0, z_mean = 0;  // mean coordination of gas, dense part, all
  double largest_aggregate = 0;       // fraction of the particles, frame mean
  double largest_solid_cluster = 0;   // particles, frame mean
  double x_amplitude = 0;
  int x_mode = 0;
  double x_noise = 0;
  double wave_amplitude = 0;
  double two_peak_frames = 0;
};

class PhaseEvidence {
 public:
  explicit PhaseEvidence(const PhaseThresholds& t = {});

  // `analysis` was computed for `frame`. Every frame needs the box and
  // diameter of the first one.
  void accumulate(const Frame& frame, const FrameAnalysis& analysis);
  void reset();

  std::size_t frames() const { return frames_; }
  Evidence evidence() const;

  // The averaged distributions (physics.md 5, thesis figs. 4.4, 4.6-4.8).
  const Histogram& phi_loc() const { return phi_loc_; }
  const Histogram& q6() const { return q6_; }
  const Histogram& coordination() const { return z_; }
  const Histogram& connection() const { return xi_; }

 private:
  void accumulate_z_profile(const Frame& frame);

  PhaseThresholds t_;
  Histogram phi_loc_, q6_, z_, xi_;
  std::optional<DensityProfile> x_profile_, z_frame_;
  SolidClusters aggregates_;
  std::vector<std::uint8_t> everyone_;
  std::size_t frames_ = 0, particles_ = 0;
  std::uint64_t gas_ = 0, dense_ = 0, crystalline_ = 0, fcc_ = 0;
  std::uint64_t z_sum_ = 0, z_gas_sum_ = 0, z_dense_sum_ = 0;
  std::uint64_t largest_aggregate_sum_ = 0, largest_solid_sum_ = 0;
  std::vector<std::uint64_t> z_counts_, z_squares_;
  std::uint64_t two_peak_frames_ = 0;
};

}  // namespace granvdw
