#pragma once
// The observables of a run of frames (docs/model.md section 5), accumulated
// frame by frame from the per-frame analysis: per-frame series (global bond
// order, mean Z and xi, solid fraction, clusters, phi_pmax, the first Fourier
// mode of the x profile, the Voronoi volume check, ...), the distributions of
// phi_loc, q6, Z and xi per frame and over all frames, g(r), and the density
// profiles along x and z with their Fourier amplitudes.
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "density/histogram.hpp"
#include "density/profile.hpp"
#include "density/rdf.hpp"
#include "frame.hpp"
#include "io/table.hpp"
#include "pipeline.hpp"

namespace granvdw {

struct ObservableSettings {
  std::size_t bins = 100;  // phi_loc and q6 histograms over [0, 1)
  double rdf_max = 5;      // g(r) range in diameters, clipped to fit the box
  std::size_t rdf_bins = 200;
  double x_bin = 1;     // profile bin widths in diameters (rounded to
  double z_bin = 0.25;  // a whole number of bins over the box)
};

// One distribution: accumulated over the frames, and each frame's counts.
struct Distribution {
  std::string name, unit, description;
  Histogram histogram;
  std::vector<BinCounts> frames;
  std::vector<double> (*sample)(const FrameAnalysis&);  // the values of one frame
};

class TrajectoryObservables {
 public:
  // The box-dependent ranges (g(r) r_max, profile bins) come from `first`,
  // a frame of the run; throws granvdw::Error if no g(r) range fits.
  TrajectoryObservables(const ObservableSettings& settings, const Frame& first);

  // Frames in selection order; `index` is the frame's index in its file.
  void add(std::size_t index, const Frame& frame, const FrameAnalysis& analysis);

  std::size_t frames() const { return axes_.rows(); }
  const io::Table& axes() const { return axes_; }      // frame, step, time
  const io::Table& series() const { return series_; }  // one row per frame
  const std::vector<Distribution>& distributions() const { return distributions_; }
  const Distribution& distribution(const std::string& name) const;
  const RadialDistribution& rdf() const { return rdf_; }
  const DensityProfile& profile_x() const { return profile_x_; }
  const DensityProfile& profile_z() const { return profile_z_; }

  // Dense-mode peak (phi_loc >= 0.3) of the phi_loc distribution over all
  // frames; empty when no cell is that dense.
  std::optional<double> phi_pmax() const;

 private:
  ObservableSettings settings_;
  io::Table axes_, series_;
  std::vector<Distribution> distributions_;
  RadialDistribution rdf_;
  DensityProfile profile_x_, profile_z_, frame_profile_x_;
};

}  // namespace granvdw
