#include "verlet_list.hpp"

#include <omp.h>

#include <algorithm>

#include "granvdw/error.hpp"
#include "granvdw/parallel.hpp"

namespace granvdw {

void VerletList::build(const State& s, const Box& box, const CellOrder& cells) {
  rx_ = s.x;
  ry_ = s.y;
  rz_ = s.z;
  cells.build_half_list(rx_, ry_, rz_, pairs_);
  build_rest(box);
}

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
  build_rest(box);
}

void VerletList::build_rest(const Box& box) {
  const std::size_t n = rx_.size();
  owner_.resize(pairs_.index.size());
#pragma omp parallel for schedule(static) if (n >= kMinParallel)
  for (std::size_t i = 0; i < n; ++i)
    std::fill(owner_.begin() + pairs_.offset[i], owner_.begin() + pairs_.offset[i + 1], static_cast<std::uint32_t>(i));
  build_touching(box);
  sweeps_ = dense();
  build_terms(!sweeps_);
  ++builds_;
}

void VerletList::set_sweep_share(double share) {
  sweep_share_ = share;
  if (rx_.empty()) return;
  sweeps_ = dense();
  if (!sweeps_ && terms_.offset.empty()) build_terms(true);
}

bool VerletList::dense() const {
  return static_cast<double>(touching_.index.size()) >= sweep_share_ * static_cast<double>(pairs_.index.size());
}

void VerletList::build_touching(const Box& box) {
  // Each partner moves less than skin/2 before the next build; 1 % more
  // covers rounding.
  const double limit = touch_ + 1.01 * skin_, limit2 = limit * limit;
  collect_rows(rx_.size(), touching_, [&] {
    return [&](std::size_t i, std::vector<std::uint32_t>& rows) {
      std::size_t count = 0;
      for (std::uint32_t q = pairs_.offset[i]; q < pairs_.offset[i + 1]; ++q) {
        const std::uint32_t j = pairs_.index[q];
        double dx = rx_[j] - rx_[i], dy = ry_[j] - ry_[i];
        const double dz = rz_[j] - rz_[i];
        box.minimum_image(dx, dy);
        if (dx * dx + dy * dy + dz * dz < limit2) {
          rows.push_back(q);
          ++count;
        }
      }
      return count;
    };
  });
}

// In parallel over blocks of rows [a, b): a row's reactions are the slots
// of lower rows that name it, and with particles in cell order those rows
// lie just below a, from the first row whose partners reach a on. Each
// block scans them in ascending slot order, so every row gets the same
// terms in the same order for any number of threads. Not numbered (a list
// that sweeps): only the rows with a wall term.
void VerletList::build_terms(bool numbered) {
  const std::size_t n = rx_.size();
  if (pairs_.index.size() + n > kTermBits) fail("Verlet list", "too many pairs to number their force terms");
  const auto pairs = static_cast<std::uint32_t>(pairs_.index.size());
  const std::vector<std::uint32_t>& off = pairs_.offset;
  const std::vector<std::uint32_t>& partner = pairs_.index;
  // highest[i]: the highest partner in rows 0..i (non-decreasing).
  std::vector<std::uint32_t> highest(n);
  std::uint32_t top = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (off[i + 1] > off[i]) top = std::max(top, partner[off[i + 1] - 1]);
    highest[i] = top;
  }
  std::vector<std::uint32_t> incoming(n, 0), place(n);
  std::vector<std::uint8_t> wall(n);
  terms_.offset.assign(n + 1, 0);
  terms_.index.resize(numbered ? 2 * static_cast<std::size_t>(pairs) + n : 0);  // an upper bound, trimmed below
  term_row_.resize(terms_.index.size());
  std::vector<std::vector<std::uint32_t>> walls_of(static_cast<std::size_t>(omp_get_max_threads()));
#pragma omp parallel if (n >= kMinParallel)
  {
    const auto threads = static_cast<std::size_t>(omp_get_num_threads());
    const auto t = static_cast<std::size_t>(omp_get_thread_num());
    const std::size_t a = n * t / threads, b = n * (t + 1) / threads;
    const std::size_t lowest = static_cast<std::size_t>(
        std::lower_bound(highest.begin(), highest.begin() + static_cast<std::ptrdiff_t>(b), a) - highest.begin());
    const auto for_each_reaction = [&](auto&& f) {  // slot q naming row j in [a, b), ascending q
      for (std::uint32_t q = off[std::min(lowest, b)]; q < off[b]; ++q)
        if (partner[q] >= a && partner[q] < b) f(q, partner[q]);
    };
    for_each_reaction([&](std::uint32_t, std::uint32_t j) { ++incoming[j]; });
    for (std::size_t i = a; i < b; ++i) {
      // Within a build a particle moves less than skin/2 (else it triggers
      // the next). A row has at least one term, so that its sum is written.
      const bool near_wall = rz_[i] - 0.5 * skin_ < walls_.low || rz_[i] + 0.5 * skin_ > walls_.high;
      wall[i] = near_wall || (off[i + 1] == off[i] && incoming[i] == 0);
      if (wall[i]) walls_of[t].push_back(static_cast<std::uint32_t>(i));
      terms_.offset[i + 1] = off[i + 1] - off[i] + wall[i] + incoming[i];
    }
#pragma omp barrier
#pragma omp single
    {
      for (std::size_t i = 0; i < n; ++i) terms_.offset[i + 1] += terms_.offset[i];
      wall_rows_.clear();
      for (const auto& w : walls_of) wall_rows_.insert(wall_rows_.end(), w.begin(), w.end());
    }
    if (numbered) {
      for (std::size_t i = a; i < b; ++i) {
        std::uint32_t e = terms_.offset[i];
        for (std::uint32_t q = off[i]; q < off[i + 1]; ++q) terms_.index[e++] = q;
        if (wall[i]) terms_.index[e++] = pairs + static_cast<std::uint32_t>(i);
        place[i] = e;
        std::fill(term_row_.begin() + terms_.offset[i], term_row_.begin() + terms_.offset[i + 1],
                  static_cast<std::uint32_t>(i));
      }
      for_each_reaction([&](std::uint32_t q, std::uint32_t j) { terms_.index[place[j]++] = q | kNegate; });
      for (std::size_t i = a; i < b; ++i) terms_.index[terms_.offset[i]] |= kRowStart;
    }
  }
  if (!numbered) {
    terms_.offset.clear();
    return;
  }
  terms_.index.resize(terms_.offset[n]);
  term_row_.resize(terms_.offset[n]);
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
