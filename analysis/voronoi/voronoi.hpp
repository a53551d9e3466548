#pragma once
// Local filling fraction phi_loc(i) = (pi/6) d^3 / V_i from the Voronoi cell
// V_i of each particle in one snapshot (physics.md section 5): periodic in x
// and y; in z either clipped by the two wall planes or periodic.
#include <vector>

#include "frame.hpp"

namespace granvdw {

// How cells close in z: at the wall planes z = zlo, zhi of the snapshot, or
// periodically with period zhi - zlo (a bulk sample without walls).
enum class ZBoundary { walls, periodic };

// The tessellation is built from the particles plus their periodic images and
// wall mirror images within a ghost margin of the box. The margin adapts to
// the frame: a cell is accepted only when the ghosts provably contain every
// point that could cut it, otherwise the margin is widened and the frame redone.
class VoronoiVolumes {
 public:
  explicit VoronoiVolumes(ZBoundary z = ZBoundary::walls) : z_(z) {}

  // Ghost margin of the first attempt (m); 0, the default, takes three mean
  // inter-particle spacings.
  void set_start_margin(double margin);

  // Throws granvdw::Error, naming the frame step, for particles outside the
  // slab, coincident particles, or cells that would need ghosts beyond one
  // box length.
  void compute(const Frame& frame);

  const std::vector<double>& volume() const { return volume_; }    // m^3, per particle
  const std::vector<double>& phi_loc() const { return phi_loc_; }  // per particle
  double margin() const { return margin_; }  // the ghost margin finally used (m)
  double total_volume() const { return total_volume_; }  // sum of volume() (m^3)

 private:
  ZBoundary z_;
  double start_margin_ = 0;
  std::vector<double> volume_, phi_loc_;
  double margin_ = 0, total_volume_ = 0;
};

}  // namespace granvdw
