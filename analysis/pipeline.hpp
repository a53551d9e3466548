#pragma once
// The per-snapshot analysis that every granvdw-analyze command shares
// (docs/model.md section 5). One neighbour list within r_c feeds the
// coordination number Z, the Steinhardt order (q4, q6, w4, w6 and the
// Lechner-Dellago q4bar, q6bar), the connection number xi, the solid-like
// flag and the solid clusters; the Voronoi cells give the volume and phi_loc
// of each particle.
#include <cstddef>
#include <span>
#include <vector>

#include "cluster/solid_clusters.hpp"
#include "frame.hpp"
#include "granvdw/neighbor_list.hpp"
#include "order/connection.hpp"
#include "order/steinhardt.hpp"
#include "voronoi/voronoi.hpp"

namespace granvdw {

struct AnalysisSettings {
  double rc = 1.01;  // neighbour cut-off r_c in units of the frame's diameter
  double d_c = 0.8;  // a bond is connected when d_6 > d_c
  int xi_min = 6;    // solid-like when xi >= xi_min
};

class FrameAnalysis {
 public:
  explicit FrameAnalysis(const AnalysisSettings& settings = {});

  // Throws granvdw::Error for a frame without a positive diameter or one the
  // parts reject (coincident particles, a particle outside the walls). One
  // FrameAnalysis serves all frames of a run; no result depends on earlier frames.
  void compute(const Frame& frame);

  const AnalysisSettings& settings() const { return settings_; }
  std::size_t size() const { return coordination_.size(); }
  double cutoff() const { return cutoff_; }  // r_c of the last frame (m)

  const NeighborList& neighbors() const { return neighbors_; }
  std::span<const int> coordination() const { return coordination_; }  // Z
  const Steinhardt& order() const { return order_; }                   // l = 4 and 6
  const ConnectionNumber& connection() const { return connection_; }   // xi, solid
  const SolidClusters& clusters() const { return clusters_; }
  const VoronoiVolumes& voronoi() const { return voronoi_; }

 private:
  AnalysisSettings settings_;
  double cutoff_ = 0;
  NeighborList neighbors_;
  std::vector<int> coordination_;
  Steinhardt order_;
  ConnectionNumber connection_;
  SolidClusters clusters_;
  VoronoiVolumes voronoi_;
};

}  // namespace granvdw
