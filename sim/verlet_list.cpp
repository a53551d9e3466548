#include "verlet_list.hpp"

#include <algorithm>

#include "granvdw/parallel.hpp"

namespace granvdw {

void VerletList::build_from(std::vector<double> x, std::vector<double> y, std::vector<double> z,
                            const Box& box) {
  rx_ = std::move(x);
  ry_ = std::move(y);
  rz_ = std::move(z);
  build_half_neighbor_list(rx_, ry_, rz_, box, r_cut_ + skin_, pairs_);
  // Counting sort of the pair slots by second partner; slots stay in
  // ascending order within a row.
  const std::size_t n = rx_.size();
  owner_.resize(pairs_.index.size());
  for (std::size_t i = 0; i < n; ++i)
    std::fill(owner_.begin() + pairs_.offset[i], owner_.begin() + pairs_.offset[i + 1], static_cast<std::uint32_t>(i));
  incoming_.offset.assign(n + 1, 0);
  for (std::uint32_t j : pairs_.index) ++incoming_.offset[j + 1];
  for (std::size_t j = 0; j < n; ++j) incoming_.offset[j + 1] += incoming_.offset[j];
  incoming_.index.resize(pairs_.index.size());
  std::vector<std::uint32_t> fill(incoming_.offset.begin(), incoming_.offset.end() - 1);
  for (std::uint32_t q = 0; q < pairs_.index.size(); ++q) incoming_.index[fill[pairs_.index[q]]++] = q;
  ++builds_;
}

bool VerletList::needs_rebuild(const State& s, const Box& box) const {
  const std::size_t n = s.size();
  if (rx_.size() != n) return true;
  const double limit2 = rebuild_distance2();
  bool moved = false;
#pragma omp parallel for schedule(static) reduction(|| : moved) if (n >= kMinParallel)
  for (std::size_t i = 0; i < n; ++i) moved = moved || displacement2(s, box, i) > limit2;
  return moved;
}

}  // namespace granvdw
