#include "verlet_list.hpp"

#include <algorithm>

#include "cell_order.hpp"
#include "granvdw/error.hpp"
#include "granvdw/parallel.hpp"

namespace granvdw {

void VerletList::build_from(std::vector<double> x, std::vector<double> y, std::vector<double> z,
                            const Box& box) {
  rx_ = std::move(x);
  ry_ = std::move(y);
  rz_ = std::move(z);
  CellOrder cells;
  cells.compute(rx_, ry_, rz_, box, reach());
  if (cells.sorted())
    cells.build_half_list(rx_, ry_, rz_, pairs_);
  else  // the same list, found through a cell grid
    build_half_neighbor_list(rx_, ry_, rz_, box, reach(), pairs_);
  const std::size_t n = rx_.size();
  owner_.resize(pairs_.index.size());
#pragma omp parallel for schedule(static) if (n >= kMinParallel)
  for (std::size_t i = 0; i < n; ++i)
    std::fill(owner_.begin() + pairs_.offset[i], owner_.begin() + pairs_.offset[i + 1], static_cast<std::uint32_t>(i));
  build_terms();
  ++builds_;
}

void VerletList::build_terms() {
  const std::size_t n = rx_.size();
  if (pairs_.index.size() + n > kTermBits) fail("Verlet list", "too many pairs to number their force terms");
  const auto pairs = static_cast<std::uint32_t>(pairs_.index.size());
  // Counting sort of the pair slots by second partner; slots stay in
  // ascending order within a row.
  std::vector<std::uint32_t> start(n + 1, 0);
  for (std::uint32_t j : pairs_.index) ++start[j + 1];
  for (std::size_t j = 0; j < n; ++j) start[j + 1] += start[j];
  std::vector<std::uint32_t> incoming(pairs);
  for (std::uint32_t q = 0; q < pairs; ++q) incoming[start[pairs_.index[q]]++] = q;
  // start[j] is now the end of j's incoming slots.
  terms_.offset.resize(n + 1);
  terms_.index.clear();
  terms_.index.reserve(2 * pairs + n);
  term_row_.clear();
  term_row_.reserve(2 * pairs + n);
  wall_rows_.clear();
  terms_.offset[0] = 0;
  std::uint32_t in_begin = 0;
  for (std::size_t i = 0; i < n; ++i) {
    for (std::uint32_t q = pairs_.offset[i]; q < pairs_.offset[i + 1]; ++q) terms_.index.push_back(q);
    // Within a build a particle moves less than skin/2 (else it triggers the
    // next). A row has at least one term, so that its sum is written.
    const bool walls = rz_[i] - 0.5 * skin_ < walls_.low || rz_[i] + 0.5 * skin_ > walls_.high;
    if (walls || (terms_.index.size() == terms_.offset[i] && in_begin == start[i])) {
      terms_.index.push_back(pairs + static_cast<std::uint32_t>(i));
      wall_rows_.push_back(static_cast<std::uint32_t>(i));
    }
    for (std::uint32_t m = in_begin; m < start[i]; ++m) terms_.index.push_back(incoming[m] | kNegate);
    in_begin = start[i];
    terms_.index[terms_.offset[i]] |= kRowStart;
    term_row_.resize(terms_.index.size(), static_cast<std::uint32_t>(i));
    terms_.offset[i + 1] = static_cast<std::uint32_t>(terms_.index.size());
  }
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
