// The simulator's cell order and its half list against the common cell-grid
// list (common/neighbor_list.hpp), entry for entry: a gas, a dense cluster in
// gas, boxes only two or three cells wide (periodic neighbours that coincide
// or wrap), particles beyond the walls, on one and two threads.
#include "cell_order.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <numeric>
#include <random>
#include <vector>

#include "granvdw/error.hpp"

namespace granvdw {
namespace {

struct Points {
  std::vector<double> x, y, z;
  void add(double px, double py, double pz) {
    x.push_back(px);
    y.push_back(py);
    z.push_back(pz);
  }
  void permute(const std::vector<std::uint32_t>& order) {
    for (auto* v : {&x, &y, &z}) {
      std::vector<double> p(v->size());
      for (std::size_t k = 0; k < p.size(); ++k) p[k] = (*v)[order[k]];
      v->swap(p);
    }
  }
};

// n uniform points in the box, the z range stretched by 0.3 beyond each wall
// (a wall may have moved away from a particle since the last build), and
// `cluster` more within a ball of radius 2.5 around the box's centre, many of
// them closer than one unit.
Points scatter(const Box& b, std::size_t n, std::size_t cluster, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  Points p;
  for (std::size_t k = 0; k < n; ++k)
    p.add(u(rng) * b.lx, u(rng) * b.ly, b.zlo - 0.3 + u(rng) * (b.zhi - b.zlo + 0.6));
  while (p.x.size() < n + cluster) {
    const double dx = 5 * u(rng) - 2.5, dy = 5 * u(rng) - 2.5, dz = 5 * u(rng) - 2.5;
    if (dx * dx + dy * dy + dz * dz > 6.25) continue;
    p.add(Box::wrap(0.5 * b.lx + dx, b.lx), Box::wrap(0.5 * b.ly + dy, b.ly), 0.5 * (b.zlo + b.zhi) + dz);
  }
  return p;
}

NeighborList half_list(const Points& p, const Box& b, double cutoff, int threads) {
  const int before = omp_get_max_threads();
  omp_set_num_threads(threads);
  CellOrder cells;
  cells.compute(p.x, p.y, p.z, b, cutoff);
  EXPECT_TRUE(cells.sorted());
  NeighborList list;
  cells.build_half_list(p.x, p.y, p.z, list);
  omp_set_num_threads(before);
  return list;
}

void expect_same_as_cell_grid(Points p, const Box& b, double cutoff) {
  CellOrder cells;
  cells.compute(p.x, p.y, p.z, b, cutoff);
  ASSERT_FALSE(cells.sorted());  // random points
  p.permute(cells.order());
  NeighborList reference;
  build_half_neighbor_list(p.x, p.y, p.z, b, cutoff, reference);
  ASSERT_GT(reference.index.size(), p.x.size());  // enough pairs to mean something
  for (const int threads : {1, 2}) {
    const NeighborList list = half_list(p, b, cutoff, threads);
    EXPECT_EQ(list.offset, reference.offset) << threads << " threads";
    EXPECT_EQ(list.index, reference.index) << threads << " threads";
  }
}

TEST(CellOrder, HalfListOfAGasAndAClusterIsTheCellGridList) {
  expect_same_as_cell_grid(scatter({40, 10, 0, 9}, 1500, 1500, 1), {40, 10, 0, 9}, 1.35);
}

TEST(CellOrder, HalfListInBoxesTwoAndThreeCellsWide) {
  for (const Box b : {Box{2.9, 30, 0, 4}, Box{4.2, 3.2, 0, 4}, Box{30, 2.8, -1, 5}}) {
    SCOPED_TRACE(testing::Message() << "box " << b.lx << " x " << b.ly);
    expect_same_as_cell_grid(scatter(b, 2500, 300, 2), b, 1.35);
  }
}

TEST(CellOrder, OrderIsStableAndSortsTheCells) {
  const Box b{40, 10, 0, 9};
  Points p = scatter(b, 3000, 0, 3);
  CellOrder cells;
  cells.compute(p.x, p.y, p.z, b, 1.35);
  const std::vector<std::uint32_t> order = cells.order();
  std::vector<std::uint32_t> seen = order;
  std::sort(seen.begin(), seen.end());
  std::vector<std::uint32_t> all(seen.size());
  std::iota(all.begin(), all.end(), 0u);
  ASSERT_EQ(seen, all);  // a permutation
  p.permute(order);
  CellOrder again;
  again.compute(p.x, p.y, p.z, b, 1.35);
  EXPECT_TRUE(again.sorted());
  EXPECT_EQ(again.order(), all);  // sorting twice changes nothing
  // x slowest: the cells' x ranges ascend along the order.
  for (std::size_t k = 1; k < order.size(); ++k) ASSERT_LE(int(p.x[k - 1] / (40 / 29.0)), int(p.x[k] / (40 / 29.0)));
}

TEST(CellOrder, RefusesAnUnsortedListAndATooLongCutOff) {
  const Box b{40, 10, 0, 9};
  const Points p = scatter(b, 100, 0, 4);
  CellOrder cells;
  cells.compute(p.x, p.y, p.z, b, 1.35);
  NeighborList list;
  EXPECT_THROW(cells.build_half_list(p.x, p.y, p.z, list), Error);
  EXPECT_THROW(cells.compute(p.x, p.y, p.z, b, 5.0), Error);
}

}  // namespace
}  // namespace granvdw
