#pragma once
// What a phase label rests on (docs/model.md section 6, thesis chapter 4),
// pooled over the frames of a run's steady part: the averaged distributions
// of phi_loc, q6, Z and xi, g(r), and the numbers read off them
// (docs/phases.md gives each definition and its thesis source).
//
// Parts of a frame:
// - dense part: in_dense_part(phi_loc), phi_loc >= phi_dense, the dense mode
//   of the phi_loc distribution;
// - gas: particles with no neighbour within r_c (N_b = 0, so q6 = 0: the
//   thesis's "peak at q6 = 0.0 for gas", 4.2.3) outside the dense part
//   (a rattler inside a packing has N_b = 0 too, but phi_loc of the packing);
//   gas_phi is their filling fraction in the volume the dense part leaves
//   (the Voronoi cells of the other particles), which does not depend on
//   the box as a fraction of N does (lever rule);
// - aggregates: connected components of the neighbour relation;
//   gas_fraction counts the particles in aggregates of fewer than
//   aggregate_min (monomers, dimers, the small clusters a cohesive gas forms).
// q6 peaks: the q6 histogram of the dense part (bins of 0.01) near hcp
// (0.485) and fcc (0.575): the peak's weight is the share of the dense part
// within q6_peak_window of the reference, its sharpness 1 - flank / peak,
// the mean density of the flanks (2 to 4 windows from the reference, both
// sides) over the mean density of the window: 0 for a flat distribution, 1
// for a peak with empty flanks, 0.5 for a peak twice its flanks.
// q6_sharpness is the larger sharpness of the peaks of weight >=
// q6_peak_weight_min (0 when neither has that weight).
// Solid clusters (thesis 2.6.4: "a cluster consists of solid-like particles
// with at least one solid-like neighbor in the same cluster") have two or
// more particles; xi12 clusters are those of particles with xi >= 12 (fig.
// 5.3 shows the xi = 12 particles). Counts and largest sizes are frame means.
// Fractions and means pool all particles of all frames. A mean over an
// empty part, and phi_pmax without a dense mode, are NaN.
//
// Profiles: the x-profile amplitude is the largest frame-averaged
// |c_k| / c_0, k = 1..profile_modes (a plug makes it large); x_noise is what
// N uniform positions give, sqrt(pi / 4N). The z profile (from the bottom
// wall) gives the traveling-wave evidence: its rms fluctuation between frames
// beyond counting noise, relative to its mean, and the fraction of frames
// with two or more peaks (runs of the 3-bin smoothed profile above wave_peak
// times the mean). The plug's motion is PlugMotion's (plug_motion.hpp), Z
// to the first minimum of g(r) FirstShell's (first_shell.hpp).
#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "cluster/solid_clusters.hpp"
#include "density/histogram.hpp"
#include "density/profile.hpp"
#include "frame.hpp"
#include "phase/first_shell.hpp"
#include "phase/phase_thresholds.hpp"
#include "phase/plug_motion.hpp"
#include "pipeline.hpp"

namespace granvdw {

struct Q6Peak {
  double reference = 0;  // 0.485 hcp, 0.575 fcc (thesis table 2.2)
  double weight = 0;     // share of the dense part within the window
  double sharpness = 0;  // 1 - flank / peak density
};

struct Evidence {
  std::size_t frames = 0, particles = 0;  // particles per frame
  // The gas.
  double isolated_fraction = 0;  // N_b = 0, of all particles (the q6 = 0 peak)
  double gas_phi = 0;            // N_b = 0 outside the dense part, filling the non-dense volume
  double free_fraction = 0;      // N_b = 0 outside the dense part, of all particles (the gas's count)
  double gas_fraction = 0;       // in aggregates of fewer than aggregate_min
  // The dense part.
  double dense_fraction = 0;
  double phi_pmax = 0;                        // highest peak of the phi_loc distribution at >= phi_dense
  double phi_pmax_all = 0;                    // highest peak of the whole phi_loc distribution
  double z_gas = 0, z_dense = 0, z_mean = 0;  // mean Z (r_c) of the aggregate gas, dense part, all
  double z12_fraction = 0;                    // of the dense part, Z >= z_crystal
  Q6Peak q6_hcp, q6_fcc;
  double q6_sharpness = 0;
  double crystalline_fraction = 0;                       // solid-like (xi >= xi_min) share of the dense part
  double fcc_fraction = 0, hcp_fraction = 0;             // of the crystalline dense particles
  double solid_clusters = 0, largest_solid_cluster = 0;  // >= 2 particles, frame means
  double xi12_clusters = 0, largest_xi12_cluster = 0;
  double largest_aggregate = 0;  // fraction of the particles, frame mean
  // g(r) and Z to its first minimum; the width of that Z only where g(r)
  // dips below shell_g_max there (a first shell), else 0.
  FirstShellResult shell;
  double z_shell_width = 0;
  // Profiles and motion.
  double x_amplitude = 0;
  int x_mode = 0;
  double x_noise = 0;
  double wave_amplitude = 0;
  double two_peak_frames = 0;
  PlugMotionResult plug;
};

// A peak of `h` near `reference` as defined above.
Q6Peak q6_peak(const Histogram& h, double reference, double window);

class PhaseEvidence {
 public:
  explicit PhaseEvidence(const PhaseThresholds& t = {});

  // `analysis` was computed for `frame`. Every frame needs the box and
  // diameter of the first one.
  void accumulate(const Frame& frame, const FrameAnalysis& analysis);
  void reset();

  std::size_t frames() const { return frames_; }
  Evidence evidence() const;

  // The averaged distributions (docs/model.md 5, thesis figs. 4.4-4.8).
  const Histogram& phi_loc() const { return phi_loc_; }
  const Histogram& q6() const { return q6_; }
  const Histogram& q6_dense() const { return q6_dense_; }
  const Histogram& coordination() const { return z_; }
  const Histogram& connection() const { return xi_; }
  const FirstShell& first_shell() const { return shell_; }
  const PlugMotion& plug_motion() const { return plug_; }

 private:
  void accumulate_z_profile(const Frame& frame);

  PhaseThresholds t_;
  Histogram phi_loc_, q6_, q6_dense_, z_, xi_;
  std::optional<DensityProfile> x_profile_, z_frame_;
  FirstShell shell_;
  PlugMotion plug_;
  SolidClusters aggregates_, xi12_;
  std::vector<std::uint8_t> mask_, dense_mask_;
  std::size_t frames_ = 0, particles_ = 0;
  std::uint64_t gas_ = 0, isolated_ = 0, free_ = 0, dense_ = 0, crystalline_ = 0, fcc_ = 0, z12_ = 0;
  std::uint64_t z_sum_ = 0, z_gas_sum_ = 0, z_dense_sum_ = 0;
  std::uint64_t largest_aggregate_sum_ = 0, largest_solid_sum_ = 0, solid_count_sum_ = 0;
  std::uint64_t largest_xi12_sum_ = 0, xi12_count_sum_ = 0;
  double gas_volume_ = 0, open_volume_ = 0;  // sums over frames (m^3)
  std::vector<std::uint64_t> z_counts_, z_squares_;
  std::uint64_t two_peak_frames_ = 0;
};

}  // namespace granvdw
