#pragma once
// Verlet list: neighbours within r_cut + skin, rebuilt once some particle has
// moved more than skin/2 since the last build (then no pair inside r_cut can
// be missing). The reference positions are part of the exact state: a
// resumed run rebuilds from them and gets the same list, in the same order.
#include <vector>

#include "granvdw/neighbor_list.hpp"
#include "state.hpp"

namespace granvdw {

class VerletList {
 public:
  VerletList(double r_cut, double skin) : r_cut_(r_cut), skin_(skin) {}

  // True if the list had to be rebuilt.
  bool update(const State& s, const Box& box);
  void build(const State& s, const Box& box);
  // Rebuild from stored reference positions (resume).
  void build_from(std::vector<double> x, std::vector<double> y, std::vector<double> z, const Box& box);

  const NeighborList& list() const { return list_; }
  const std::vector<double>& ref_x() const { return rx_; }
  const std::vector<double>& ref_y() const { return ry_; }
  const std::vector<double>& ref_z() const { return rz_; }
  std::int64_t builds() const { return builds_; }

 private:
  double r_cut_, skin_;
  std::vector<double> rx_, ry_, rz_;
  NeighborList list_;
  std::int64_t builds_ = 0;
};

}  // namespace granvdw
