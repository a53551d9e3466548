#pragma once
// Neighbour search shared by the simulator (Verlet list with skin) and the
// analyzer (bonds within r_c): a cell grid, periodic in x and y, open in z,
// and a full neighbour list in compressed-row form.
#include <omp.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "granvdw/box.hpp"
#include "granvdw/parallel.hpp"

namespace granvdw {

// Each pair appears twice (i in j's row and j in i's row); rows are sorted by
// index, so the list -- and every sum over it -- is the same whatever the
// thread count or the order in which cells were visited.
struct NeighborList {
  std::vector<std::uint32_t> offset{0};  // n + 1 entries
  std::vector<std::uint32_t> index;

  std::size_t size() const { return offset.size() - 1; }
  std::span<const std::uint32_t> of(std::size_t i) const {
    return {index.data() + offset[i], index.data() + offset[i + 1]};
  }
  std::size_t count(std::size_t i) const { return offset[i + 1] - offset[i]; }
};

// Fills `out` with rows 0..n-1 in parallel: each thread makes its own
// `rows_maker()` (a callable with the thread's scratch) and calls it as
// append(i, rows) for a contiguous block of rows i in order, appending row
// i's entries to `rows` and returning their number. The blocks are then
// copied into place, so the list does not depend on the thread count.
template <class RowsMaker>
void collect_rows(std::size_t n, NeighborList& out, RowsMaker&& rows_maker) {
  std::vector<std::uint32_t> count(n, 0);
  out.offset.assign(n + 1, 0);
#pragma omp parallel if (n >= kMinParallel)
  {
    const auto threads = static_cast<std::size_t>(omp_get_num_threads());
    const auto t = static_cast<std::size_t>(omp_get_thread_num());
    const std::size_t first = n * t / threads, last = n * (t + 1) / threads;
    std::vector<std::uint32_t> rows;
    rows.reserve(8 * (last - first));
    auto append = rows_maker();
    for (std::size_t i = first; i < last; ++i) count[i] = static_cast<std::uint32_t>(append(i, rows));
#pragma omp barrier
#pragma omp single
    {
      for (std::size_t i = 0; i < n; ++i) out.offset[i + 1] = out.offset[i] + count[i];
      out.index.resize(out.offset[n]);
    }
    std::copy(rows.begin(), rows.end(), out.index.begin() + out.offset[first]);
  }
}

// Cells of edge >= cutoff over a box, periodic in x and y; in z from the
// lower wall (or the lowest centre below it) to the upper wall (or the
// highest centre above it). Periodic directions use the minimum image, so the
// cut-off must stay below half of lx and ly. The one definition of the cells
// for CellGrid and the simulator's cell order.
struct CellGeometry {
  CellGeometry(std::span<const double> z, const Box& box, double cutoff);
  int nx, ny, nz;
  double lx, ly, hx, hy, hz, zmin;
  // The cell coordinates of a centre.
  int ix(double x) const { return std::clamp(static_cast<int>(Box::wrap(x, lx) / hx), 0, nx - 1); }
  int iy(double y) const { return std::clamp(static_cast<int>(Box::wrap(y, ly) / hy), 0, ny - 1); }
  int iz(double z) const { return std::clamp(static_cast<int>((z - zmin) / hz), 0, nz - 1); }
};

// Offsets that reach each cell of a periodic row of n cells once: -1, 0, 1,
// or fewer where the row is shorter than three cells. Returns their number.
int periodic_offsets(int n, int out[3]);

// Cells of edge >= cutoff (CellGeometry), numbered with z slowest.
class CellGrid {
 public:
  void build(std::span<const double> x, std::span<const double> y, std::span<const double> z,
             const Box& box, double cutoff);

  int nx() const { return nx_; }
  int ny() const { return ny_; }
  int nz() const { return nz_; }
  std::size_t cell_of(std::size_t i) const { return cell_of_[i]; }
  // Particles of cell c, in ascending index order.
  std::span<const std::uint32_t> particles(std::size_t c) const {
    return {sorted_.data() + start_[c], sorted_.data() + start_[c + 1]};
  }
  // The distinct cells adjacent to (and including) c, periodic in x and y.
  int neighbor_cells(std::size_t c, std::size_t out[27]) const;
  // The particles of those cells, as few spans: three cells in a row along
  // x are one span unless the row wraps around the box.
  int neighbor_particles(std::size_t c, std::span<const std::uint32_t> out[27]) const;

 private:
  // Cell c's coordinates and the x, y offsets that reach each periodic
  // neighbour once (fewer than three where the grid is narrower).
  struct Stencil {
    int ix, iy, iz, nox, noy;
    int ox[3], oy[3];
  };
  Stencil stencil(std::size_t c) const;
  int nx_ = 0, ny_ = 0, nz_ = 0;
  std::vector<std::uint32_t> cell_of_, start_, sorted_;
};

// All pairs with centre distance < cutoff (minimum image in x, y).
void build_neighbor_list(std::span<const double> x, std::span<const double> y,
                         std::span<const double> z, const Box& box, double cutoff,
                         NeighborList& out);
// The same pairs, each once: row i holds only neighbours j > i.
void build_half_neighbor_list(std::span<const double> x, std::span<const double> y,
                              std::span<const double> z, const Box& box, double cutoff,
                              NeighborList& out);

}  // namespace granvdw
