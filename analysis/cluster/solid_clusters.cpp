#include "cluster/solid_clusters.hpp"

#include <algorithm>
#include <numeric>
#include <string>

#include "granvdw/error.hpp"

namespace granvdw {

void SolidClusters::compute(std::span<const std::uint8_t> solid, const NeighborList& neighbors) {
  const std::size_t n = neighbors.size();
  if (solid.size() != n)
    fail("SolidClusters", "solid mask has " + std::to_string(solid.size()) +
                              " entries for a neighbour list of " + std::to_string(n));

  // Union-find in which the root is always the smallest index of its set:
  // that makes the root the tie-break key and the result independent of the
  // order in which bonds are merged.
  std::vector<std::uint32_t> parent(n);
  std::iota(parent.begin(), parent.end(), 0u);
  const auto find = [&parent](std::uint32_t a) {
    while (parent[a] != a) a = parent[a] = parent[parent[a]];
    return a;
  };
  for (std::uint32_t i = 0; i < n; ++i) {
    if (!solid[i]) continue;
    for (const std::uint32_t j : neighbors.of(i)) {
      if (j >= i || !solid[j]) continue;
      const std::uint32_t a = find(i), b = find(j);
      if (a < b) parent[b] = a; else parent[a] = b;
    }
  }

  // Roots in ascending index order, then stably by decreasing size.
  std::vector<std::size_t> size_of_root(n, 0);
  std::vector<std::uint32_t> roots;
  for (std::uint32_t i = 0; i < n; ++i)
    if (solid[i]) {
      const std::uint32_t r = find(i);
      if (r == i) roots.push_back(i);
      ++size_of_root[r];
    }
  std::stable_sort(roots.begin(), roots.end(), [&](std::uint32_t a, std::uint32_t b) {
    return size_of_root[a] > size_of_root[b];
  });
  std::vector<int> id_of_root(n, -1);
  sizes_.resize(roots.size());
  for (std::size_t k = 0; k < roots.size(); ++k) {
    id_of_root[roots[k]] = static_cast<int>(k);
    sizes_[k] = size_of_root[roots[k]];
  }
  ids_.resize(n);
  for (std::uint32_t i = 0; i < n; ++i) ids_[i] = solid[i] ? id_of_root[find(i)] : -1;
}

}  // namespace granvdw
