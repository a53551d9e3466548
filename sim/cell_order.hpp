#pragma once
// The simulator's particle order: cells of edge >= the Verlet list's reach
// (CellGeometry, as CellGrid draws them), taken with x slowest and z fastest, ascending index within a cell. The box
// is long in x, so a particle's partners lie within about one y-z
// cross-section (~150 particles in the thesis box) in index, and the threads'
// ranges (chunks.hpp) meet at small y-z faces. Once the particles are in this
// order, the neighbourhood of a cell is nine runs of consecutive indices (one
// per x-y neighbour column, three cells along z): the half list is built from
// them with no index indirection, no test of j > i per candidate and no sort.
#include <cstdint>
#include <span>
#include <vector>

#include "granvdw/box.hpp"
#include "granvdw/neighbor_list.hpp"

namespace granvdw {

class CellOrder {
 public:
  // The cells of the positions in `box` (periodic in x and y; z may reach
  // beyond the walls); the cut-off must stay below half of lx and ly.
  void compute(std::span<const double> x, std::span<const double> y, std::span<const double> z, const Box& box,
               double cutoff);

  // Particle indices in cell order.
  std::vector<std::uint32_t> order() const;
  // Describes the particles after they are reordered as particle k <-
  // particle order[k] (for order(): in cell order).
  void permute(const std::vector<std::uint32_t>& order);
  // Whether the particles are in cell order already.
  bool sorted() const { return sorted_; }

  // For particles in cell order (sorted()), the pairs closer than the
  // cut-off, each once in the row of its lower index, rows ascending: the
  // list build_half_neighbor_list gives, entry for entry.
  void build_half_list(std::span<const double> x, std::span<const double> y, std::span<const double> z,
                       NeighborList& out) const;

 private:
  int nx_ = 0, ny_ = 0, nz_ = 0;
  double cutoff_ = 0, lx_ = 0, ly_ = 0;
  std::vector<std::uint32_t> cell_;   // of each particle: (ix ny + iy) nz + iz
  std::vector<std::uint32_t> start_;  // of each cell: its first place in cell order, and the end
  bool sorted_ = false;
};

}  // namespace granvdw
