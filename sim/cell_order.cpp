#include "cell_order.hpp"

#include <algorithm>
#include <array>

#include "granvdw/error.hpp"
#include "granvdw/parallel.hpp"

namespace granvdw {
namespace {

struct Run {
  std::uint32_t begin, end;  // particles [begin, end)
};

}  // namespace

void CellOrder::compute(std::span<const double> x, std::span<const double> y, std::span<const double> z,
                        const Box& box, double cutoff) {
  const std::size_t n = x.size();
  const CellGeometry g(z, box, cutoff);
  cutoff_ = cutoff;
  lx_ = box.lx;
  ly_ = box.ly;
  nx_ = g.nx;
  ny_ = g.ny;
  nz_ = g.nz;
  cell_.resize(n);
#pragma omp parallel for schedule(static) if (n >= kMinParallel)
  for (std::size_t i = 0; i < n; ++i)
    cell_[i] = static_cast<std::uint32_t>((static_cast<std::size_t>(g.ix(x[i])) * ny_ + g.iy(y[i])) * nz_ +
                                          g.iz(z[i]));
  start_.assign(static_cast<std::size_t>(nx_) * ny_ * nz_ + 1, 0);
  for (const std::uint32_t c : cell_) ++start_[c + 1];
  for (std::size_t c = 1; c < start_.size(); ++c) start_[c] += start_[c - 1];
  sorted_ = std::is_sorted(cell_.begin(), cell_.end());
}

void CellOrder::permute(const std::vector<std::uint32_t>& order) {
  std::vector<std::uint32_t> cell(order.size());
  for (std::size_t k = 0; k < order.size(); ++k) cell[k] = cell_[order[k]];
  cell_.swap(cell);
  sorted_ = std::is_sorted(cell_.begin(), cell_.end());
}

std::vector<std::uint32_t> CellOrder::order() const {
  std::vector<std::uint32_t> order(cell_.size());
  std::vector<std::uint32_t> fill(start_.begin(), start_.end() - 1);
  for (std::size_t i = 0; i < cell_.size(); ++i) order[fill[cell_[i]]++] = static_cast<std::uint32_t>(i);
  return order;
}

void CellOrder::build_half_list(std::span<const double> x, std::span<const double> y, std::span<const double> z,
                                NeighborList& out) const {
  if (!sorted_) fail("neighbour search", "the particles are not in cell order");
  const std::size_t n = cell_.size();
  const double rc2 = cutoff_ * cutoff_, lx = lx_, ly = ly_, hx = 0.5 * lx, hy = 0.5 * ly;
  int ox[3], oy[3];
  const int nox = periodic_offsets(nx_, ox), noy = periodic_offsets(ny_, oy);
  collect_rows(n, out, [&] {
    // The runs around the last particle's cell (UINT32_MAX: none yet), and
    // room for a row's candidates, its neighbours moved to the front.
    return [&, runs = std::array<Run, 9>{}, nruns = 0, cell = std::uint32_t{UINT32_MAX},
            scratch = std::vector<std::uint32_t>{}](std::size_t i, std::vector<std::uint32_t>& rows) mutable {
      if (cell_[i] != cell) {  // the runs of a new cell, in ascending order
        cell = cell_[i];
        const int ix = static_cast<int>(cell / (static_cast<std::uint32_t>(ny_) * nz_));
        const int iy = static_cast<int>(cell / nz_ % ny_), iz = static_cast<int>(cell % nz_);
        const int zlo = std::max(iz - 1, 0), zhi = std::min(iz + 1, nz_ - 1);
        nruns = 0;
        std::size_t candidates = 0;
        for (int a = 0; a < nox; ++a)
          for (int b = 0; b < noy; ++b) {
            const std::size_t column = (static_cast<std::size_t>((ix + ox[a] + nx_) % nx_) * ny_ +
                                        static_cast<std::size_t>((iy + oy[b] + ny_) % ny_)) * nz_;
            const Run r{start_[column + zlo], start_[column + zhi + 1]};
            if (r.begin == r.end) continue;
            int k = nruns++;
            for (; k > 0 && runs[k - 1].begin > r.begin; --k) runs[k] = runs[k - 1];
            runs[k] = r;
            candidates += r.end - r.begin;
          }
        if (scratch.size() < candidates) scratch.resize(candidates);
      }
      std::uint32_t* row = scratch.data();
      std::size_t m = 0;
      const double xi = x[i], yi = y[i], zi = z[i];
      for (int k = 0; k < nruns; ++k)
        // Branch-free, and the same arithmetic as build_half_neighbor_list.
        for (std::uint32_t j = std::max(runs[k].begin, static_cast<std::uint32_t>(i + 1)); j < runs[k].end; ++j) {
          const double dx = minimum_image(x[j] - xi, hx, lx), dy = minimum_image(y[j] - yi, hy, ly);
          const double dz = z[j] - zi;
          row[m] = j;
          m += dx * dx + dy * dy + dz * dz < rc2;
        }
      rows.insert(rows.end(), row, row + m);
      return m;
    };
  });
}

}  // namespace granvdw
