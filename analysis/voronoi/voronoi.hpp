#pragma once
// Local filling fraction phi_loc(i) = (pi/6) d^3 / V_i from the Voronoi cell
// V_i of each particle in one snapshot (docs/model.md section 5): periodic in x
// and y; in z either clipped by the two wall planes or periodic.
// V_i = {r : |r - r_i| <= |r - r_j| for all j}, the set of points nearer to
// centre i than to any other (voronoi.cpp: how it is computed exactly).
// References: G. Voronoi, J. Reine Angew. Math. 134, 198 (1908),
// doi:10.1515/crll.1908.134.198 (the tessellation); thesis 4.2.1 (phi_loc and
// its distribution over the steady snapshots).
#include <cstddef>
#include <vector>

#include "frame.hpp"

namespace granvdw {

// How cells close in z: at the wall planes z = zlo, zhi of the snapshot, or
// periodically with period zhi - zlo (a bulk sample without walls).
enum class ZBoundary { walls, periodic };

// The box is cut into slabs along x, each tessellated on its own (and in
// parallel): its particles plus the periodic images, wall mirror images and
// other slabs' particles within a ghost margin, plus every further image that
// could cut one of its cells, until each cell provably sees all the points
// that cut it. The volumes come out bit for bit the same whatever the slabs,
// the margin or the number of threads.
class VoronoiVolumes {
 public:
  explicit VoronoiVolumes(ZBoundary z = ZBoundary::walls) : z_(z) {}

  // Ghost margin around each slab at the first attempt (m); 0, the default,
  // takes 1.5 mean inter-particle spacings of the slab. Only the time taken
  // depends on it: a wide one costs ghosts in every slab.
  void set_start_margin(double margin);
  // Number of slabs along x; 0, the default, makes them about twelve mean
  // inter-particle spacings wide.
  void set_slabs(std::size_t count) { slabs_ = count; }

  // Throws granvdw::Error, naming the frame step, for particles outside the
  // walls or coincident particles.
  void compute(const Frame& frame);

  const std::vector<double>& volume() const { return volume_; }    // m^3, per particle
  const std::vector<double>& phi_loc() const { return phi_loc_; }  // per particle
  // How far beyond its slab the ghosts of the widest-reaching slab had to be
  // complete (m): the margin, or farther where a cell needed it.
  double margin() const { return margin_; }
  double total_volume() const { return total_volume_; }  // sum of volume() (m^3)

 private:
  ZBoundary z_;
  double start_margin_ = 0;
  std::size_t slabs_ = 0;
  std::vector<double> volume_, phi_loc_;
  double margin_ = 0, total_volume_ = 0;
};

}  // namespace granvdw
