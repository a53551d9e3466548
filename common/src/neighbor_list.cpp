#include "granvdw/neighbor_list.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

#include "granvdw/error.hpp"
#include "granvdw/parallel.hpp"

namespace granvdw {
int periodic_offsets(int n, int out[3]) {
  const int count = std::min(n, 3);
  for (int k = 0; k < count; ++k) out[k] = count == 3 ? k - 1 : k;
  return count;
}

CellGeometry::CellGeometry(std::span<const double> z, const Box& box, double cutoff) : lx(box.lx), ly(box.ly) {
  if (!(cutoff > 0) || cutoff >= 0.5 * std::min(box.lx, box.ly))
    fail("neighbour search", "cut-off must be positive and below half the periodic box edges");
  nx = std::max(1, static_cast<int>(box.lx / cutoff));
  ny = std::max(1, static_cast<int>(box.ly / cutoff));
  hx = box.lx / nx;
  hy = box.ly / ny;
  double zmax = box.zhi;
  zmin = box.zlo;
  for (const double zi : z) {
    zmin = std::min(zmin, zi);
    zmax = std::max(zmax, zi);
  }
  nz = std::max(1, static_cast<int>((zmax - zmin) / cutoff));
  hz = std::max((zmax - zmin) / nz, cutoff);
}

void CellGrid::build(std::span<const double> x, std::span<const double> y,
                     std::span<const double> z, const Box& box, double cutoff) {
  const std::size_t n = x.size();
  const CellGeometry g(z, box, cutoff);
  nx_ = g.nx;
  ny_ = g.ny;
  nz_ = g.nz;
  const std::size_t ncell = static_cast<std::size_t>(nx_) * ny_ * nz_;
  cell_of_.resize(n);
  start_.assign(ncell + 1, 0);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t c = (static_cast<std::size_t>(g.iz(z[i])) * ny_ + g.iy(y[i])) * nx_ + g.ix(x[i]);
    cell_of_[i] = static_cast<std::uint32_t>(c);
    ++start_[c + 1];
  }
  for (std::size_t c = 0; c < ncell; ++c) start_[c + 1] += start_[c];
  sorted_.resize(n);
  std::vector<std::uint32_t> fill(start_.begin(), start_.end() - 1);
  for (std::size_t i = 0; i < n; ++i) sorted_[fill[cell_of_[i]]++] = static_cast<std::uint32_t>(i);
}

CellGrid::Stencil CellGrid::stencil(std::size_t c) const {
  Stencil s;
  s.ix = static_cast<int>(c % nx_);
  s.iy = static_cast<int>((c / nx_) % ny_);
  s.iz = static_cast<int>(c / (static_cast<std::size_t>(nx_) * ny_));
  s.nox = periodic_offsets(nx_, s.ox);
  s.noy = periodic_offsets(ny_, s.oy);
  return s;
}

int CellGrid::neighbor_cells(std::size_t c, std::size_t out[27]) const {
  const Stencil s = stencil(c);
  int k = 0;
  for (int dz = -1; dz <= 1; ++dz) {
    const int jz = s.iz + dz;
    if (jz < 0 || jz >= nz_) continue;
    for (int b = 0; b < s.noy; ++b) {
      const int jy = (s.iy + s.oy[b] + ny_) % ny_;
      for (int a = 0; a < s.nox; ++a) {
        const int jx = (s.ix + s.ox[a] + nx_) % nx_;
        out[k++] = (static_cast<std::size_t>(jz) * ny_ + jy) * nx_ + jx;
      }
    }
  }
  return k;
}

int CellGrid::neighbor_particles(std::size_t c, std::span<const std::uint32_t> out[27]) const {
  const Stencil s = stencil(c);
  const int ix = s.ix;
  const bool row = nx_ >= 3 && ix >= 1 && ix <= nx_ - 2;  // cells ix - 1 .. ix + 1 are adjacent in memory
  auto span = [&](std::size_t first, std::size_t last) {  // particles of cells [first, last)
    return std::span<const std::uint32_t>(sorted_.data() + start_[first], sorted_.data() + start_[last]);
  };
  int k = 0;
  for (int dz = -1; dz <= 1; ++dz) {
    const int jz = s.iz + dz;
    if (jz < 0 || jz >= nz_) continue;
    for (int b = 0; b < s.noy; ++b) {
      const int jy = (s.iy + s.oy[b] + ny_) % ny_;
      const std::size_t base = (static_cast<std::size_t>(jz) * ny_ + jy) * nx_;
      if (row) {
        out[k++] = span(base + ix - 1, base + ix + 2);
        continue;
      }
      for (int a = 0; a < s.nox; ++a) {
        const std::size_t jx = static_cast<std::size_t>((ix + s.ox[a] + nx_) % nx_);
        out[k++] = span(base + jx, base + jx + 1);
      }
    }
  }
  return k;
}

namespace {

void build_list(std::span<const double> x, std::span<const double> y, std::span<const double> z,
                const Box& box, double cutoff, bool half, NeighborList& out) {
  const std::size_t n = x.size();
  CellGrid grid;
  grid.build(x, y, z, box, cutoff);
  const double rc2 = cutoff * cutoff, hx = 0.5 * box.lx, hy = 0.5 * box.ly;

  collect_rows(n, out, [&] {
    // The spans around the last particle's cell (SIZE_MAX: none yet).
    return [&, near = std::array<std::span<const std::uint32_t>, 27>{}, nc = 0, cell = std::size_t{SIZE_MAX}](
               std::size_t i, std::vector<std::uint32_t>& rows) mutable {
      if (grid.cell_of(i) != cell) {  // neighbours in memory often share a cell
        cell = grid.cell_of(i);
        nc = grid.neighbor_particles(cell, near.data());
      }
      const std::size_t row_start = rows.size();
      std::size_t candidates = 0;
      for (int k = 0; k < nc; ++k) candidates += near[k].size();
      rows.resize(row_start + candidates);
      // Branch-free: whether a candidate is a neighbour is as good as random.
      std::uint32_t* row = rows.data() + row_start;
      std::size_t m = 0;
      const double xi = x[i], yi = y[i], zi = z[i];
      for (int k = 0; k < nc; ++k)
        for (std::uint32_t j : near[k]) {
          const double dx = minimum_image(x[j] - xi, hx, box.lx), dy = minimum_image(y[j] - yi, hy, box.ly);
          const double dz = z[j] - zi;
          row[m] = j;
          m += (dx * dx + dy * dy + dz * dz < rc2) & (j != i) & (!half || j > i);
        }
      rows.resize(row_start + m);
      std::sort(rows.begin() + static_cast<std::ptrdiff_t>(row_start), rows.end());
      return m;
    };
  });
}

}  // namespace

void build_neighbor_list(std::span<const double> x, std::span<const double> y,
                         std::span<const double> z, const Box& box, double cutoff,
                         NeighborList& out) {
  build_list(x, y, z, box, cutoff, false, out);
}

void build_half_neighbor_list(std::span<const double> x, std::span<const double> y,
                              std::span<const double> z, const Box& box, double cutoff,
                              NeighborList& out) {
  build_list(x, y, z, box, cutoff, true, out);
}

}  // namespace granvdw
