#pragma once
// Verlet list: each pair within r_cut + skin once (row i holds j > i), and
// for every particle the pairs in which it is the second partner, so that
// forces can be computed once per pair and still gathered per particle in a
// fixed order (bit-identical for any thread count). Rebuilt once a particle
// has moved more than skin/2 since the last build; the reference positions
// are part of the exact state, so a resumed run gets the same list.
#include <vector>

#include "granvdw/neighbor_list.hpp"
#include "state.hpp"

namespace granvdw {

class VerletList {
 public:
  VerletList(double r_cut, double skin) : r_cut_(r_cut), skin_(skin) {}

  // No list yet, or some particle moved more than skin/2 since the build.
  bool needs_rebuild(const State& s, const Box& box) const;
  void build(const State& s, const Box& box) { build_from(s.x, s.y, s.z, box); }
  // Rebuild from stored reference positions (resume).
  void build_from(std::vector<double> x, std::vector<double> y, std::vector<double> z, const Box& box);
  // Squared displacement of particle i from its reference position.
  double displacement2(const State& s, const Box& box, std::size_t i) const {
    double dx = s.x[i] - rx_[i], dy = s.y[i] - ry_[i];
    const double dz = s.z[i] - rz_[i];
    box.minimum_image(dx, dy);
    return dx * dx + dy * dy + dz * dz;
  }
  double rebuild_distance2() const { return 0.25 * skin_ * skin_; }

  const NeighborList& pairs() const { return pairs_; }        // row i: partners j > i
  const NeighborList& incoming() const { return incoming_; }  // row j: pair slots (i, j), i < j
  // First partner (row) of each pair slot: lets the force kernel run over
  // the slots as one flat, vectorisable loop instead of short rows.
  const std::vector<std::uint32_t>& owner() const { return owner_; }
  const std::vector<double>& ref_x() const { return rx_; }
  const std::vector<double>& ref_y() const { return ry_; }
  const std::vector<double>& ref_z() const { return rz_; }
  std::int64_t builds() const { return builds_; }

 private:
  double r_cut_, skin_;
  std::vector<double> rx_, ry_, rz_;
  NeighborList pairs_, incoming_;
  std::vector<std::uint32_t> owner_;
  std::int64_t builds_ = 0;
};

}  // namespace granvdw
