#pragma once
// Solid clusters (docs/model.md section 5): connected components of the
// solid-like particles under the neighbour relation. Ids run from 0 (the
// largest cluster) in order of decreasing size; clusters of equal size are
// ordered by their smallest particle index, so the numbering is a function of
// the snapshot alone.
// Reference: P. R. ten Wolde, M. J. Ruiz-Montero and D. Frenkel, J. Chem.
// Phys. 104, 9932 (1996), doi:10.1063/1.471721 (clusters of solid-like
// particles); thesis 5.1, fig. 5.3.
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "granvdw/neighbor_list.hpp"

namespace granvdw {

class SolidClusters {
 public:
  // solid[i] != 0 marks a solid-like particle (ConnectionNumber::solid()).
  void compute(std::span<const std::uint8_t> solid, const NeighborList& neighbors);

  // Cluster id of each particle, -1 for particles that are not solid-like.
  std::span<const int> ids() const { return ids_; }
  // Size of each cluster, by id.
  std::span<const std::size_t> sizes() const { return sizes_; }
  std::size_t count() const { return sizes_.size(); }
  // Size of the largest cluster, 0 if there is none.
  std::size_t largest() const { return sizes_.empty() ? 0 : sizes_.front(); }

 private:
  std::vector<int> ids_;
  std::vector<std::size_t> sizes_;
};

}  // namespace granvdw
