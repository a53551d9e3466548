#include "cluster/solid_clusters.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <queue>
#include <random>
#include <utility>
#include <vector>

#include "analysis/lattices.hpp"
#include "granvdw/error.hpp"
#include "order/connection.hpp"
#include "order/steinhardt.hpp"

namespace granvdw {
namespace {

constexpr double kD = 70e-6;

NeighborList from_edges(std::size_t n, const std::vector<std::pair<std::uint32_t, std::uint32_t>>& edges) {
  std::vector<std::vector<std::uint32_t>> rows(n);
  for (auto [a, b] : edges) {
    rows[a].push_back(b);
    rows[b].push_back(a);
  }
  NeighborList nl;
  for (auto& r : rows) {
    std::sort(r.begin(), r.end());
    nl.index.insert(nl.index.end(), r.begin(), r.end());
    nl.offset.push_back(static_cast<std::uint32_t>(nl.index.size()));
  }
  return nl;
}

TEST(SolidClusters, HandmadeGraph) {
  // {0,3,4}; {1,5} and {2,7} tie, ordered by smallest index; 6 is not solid,
  // so it joins neither {1,5} nor {8}.
  const NeighborList nl = from_edges(9, {{0, 3}, {3, 4}, {1, 5}, {2, 7}, {5, 6}, {6, 8}});
  const std::vector<std::uint8_t> solid = {1, 1, 1, 1, 1, 1, 0, 1, 1};
  SolidClusters c;
  c.compute(solid, nl);
  EXPECT_EQ(std::vector<int>(c.ids().begin(), c.ids().end()),
            (std::vector<int>{0, 1, 2, 0, 0, 1, -1, 2, 3}));
  EXPECT_EQ(std::vector<std::size_t>(c.sizes().begin(), c.sizes().end()),
            (std::vector<std::size_t>{3, 2, 2, 1}));
  EXPECT_EQ(c.count(), 4u);
  EXPECT_EQ(c.largest(), 3u);
}

TEST(SolidClusters, NoSolidParticles) {
  const NeighborList nl = from_edges(4, {{0, 1}, {2, 3}});
  SolidClusters c;
  c.compute(std::vector<std::uint8_t>(4, 0), nl);
  EXPECT_EQ(c.count(), 0u);
  EXPECT_EQ(c.largest(), 0u);
  EXPECT_TRUE(std::ranges::all_of(c.ids(), [](int id) { return id == -1; }));
}

// Against a breadth-first search on a random geometric graph.
TEST(SolidClusters, BruteForceComponents) {
  Frame f;
  f.box = {15 * kD, 15 * kD, 0, 15 * kD};
  std::mt19937_64 rng(29);
  std::uniform_real_distribution<double> u(0, 15 * kD);
  std::bernoulli_distribution coin(0.7);
  std::vector<std::uint8_t> solid;
  for (int i = 0; i < 3000; ++i) {
    f.x.push_back(u(rng));
    f.y.push_back(u(rng));
    f.z.push_back(u(rng));
    solid.push_back(coin(rng));
  }
  const NeighborList nl = neighbors(f, 1.0 * kD);
  SolidClusters c;
  c.compute(solid, nl);

  std::vector<int> component(f.size(), -1);
  std::vector<std::pair<std::size_t, std::uint32_t>> found;  // (size, smallest index)
  for (std::uint32_t s = 0; s < f.size(); ++s) {
    if (!solid[s] || component[s] >= 0) continue;
    const int id = static_cast<int>(found.size());
    std::queue<std::uint32_t> todo;
    todo.push(s);
    component[s] = id;
    std::size_t size = 0;
    while (!todo.empty()) {
      const std::uint32_t i = todo.front();
      todo.pop();
      ++size;
      for (std::uint32_t j : nl.of(i))
        if (solid[j] && component[j] < 0) {
          component[j] = id;
          todo.push(j);
        }
    }
    found.push_back({size, s});
  }
  ASSERT_GT(found.size(), 10u);
  ASSERT_EQ(c.count(), found.size());
  // Expected order: size descending, then smallest index ascending.
  std::vector<int> rank(found.size());
  std::vector<int> order(found.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = static_cast<int>(k);
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return found[a].first > found[b].first; });
  for (std::size_t k = 0; k < order.size(); ++k) rank[order[k]] = static_cast<int>(k);
  for (std::size_t i = 0; i < f.size(); ++i)
    EXPECT_EQ(c.ids()[i], component[i] < 0 ? -1 : rank[component[i]]);
  for (std::size_t k = 0; k < order.size(); ++k) EXPECT_EQ(c.sizes()[k], found[order[k]].first);
}

// ---------------------------------------------------------------------------
// Perfect fcc blocks spanning the periodic y and the height between the walls,
// in a dilute hard-sphere gas: the physical situation of a plug.

struct Scene {
  Frame frame;
  std::vector<int> block;  // index of the block a particle belongs to, -1 for gas
};

// Blocks of (cells along x, x of the first layer in d), a box lx d long.
Scene blocks_in_gas(std::vector<std::pair<int, double>> blocks, double lx, int ngas,
                    unsigned seed) {
  Scene s;
  Frame& f = s.frame;
  for (std::size_t b = 0; b < blocks.size(); ++b) {
    const Frame part = lattice::fcc({blocks[b].first, 4, 4}, kD);
    f.box = part.box;
    for (std::size_t i = 0; i < part.size(); ++i) {
      f.x.push_back(part.x[i] + blocks[b].second * kD);
      f.y.push_back(part.y[i]);
      f.z.push_back(part.z[i]);
      s.block.push_back(static_cast<int>(b));
    }
  }
  f.diameter = kD;
  f.box.lx = lx * kD;
  // Random sequential addition: no overlaps with the blocks, the gas or the walls.
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> ux(0, f.box.lx), uy(0, f.box.ly),
      uz(f.box.zlo + 0.5 * kD, f.box.zhi - 0.5 * kD);
  for (int added = 0; added < ngas;) {
    const double x = ux(rng), y = uy(rng), z = uz(rng);
    bool free = true;
    for (std::size_t j = 0; j < f.size() && free; ++j) {
      double dx = f.x[j] - x, dy = f.y[j] - y;
      const double dz = f.z[j] - z;
      f.box.minimum_image(dx, dy);
      free = dx * dx + dy * dy + dz * dz >= kD * kD;
    }
    if (!free) continue;
    f.x.push_back(x);
    f.y.push_back(y);
    f.z.push_back(z);
    s.block.push_back(-1);
    ++added;
  }
  return s;
}

struct Pipeline {
  NeighborList nl;
  Steinhardt order;
  ConnectionNumber connection;
  SolidClusters clusters;

  explicit Pipeline(const Frame& f) {
    nl = neighbors(f, 1.01 * kD);
    order.compute(f, nl);
    connection.compute(order, nl);
    clusters.compute(connection.solid(), nl);
  }
};

TEST(SolidClusters, CrystalSlabInGas) {
  const Scene s = blocks_in_gas({{4, 10.0}}, 30, 150, 31);
  const Pipeline p(s.frame);
  std::size_t solid_in_slab = 0, slab = 0;
  for (std::size_t i = 0; i < s.frame.size(); ++i) {
    const bool in_slab = s.block[i] == 0;
    slab += in_slab;
    if (!in_slab) {
      EXPECT_EQ(p.connection.solid()[i], 0) << "gas particle " << i;
      EXPECT_EQ(p.clusters.ids()[i], -1);
      continue;
    }
    solid_in_slab += p.connection.solid()[i];
    if (p.nl.count(i) == 12) {
      EXPECT_EQ(p.clusters.ids()[i], 0) << "bulk particle " << i;
    }
  }
  std::printf("slab: %zu of %zu particles solid-like, in %zu cluster(s)\n", solid_in_slab, slab,
              p.clusters.count());
  EXPECT_EQ(p.clusters.count(), 1u);
  EXPECT_EQ(p.clusters.largest(), solid_in_slab);
}

TEST(SolidClusters, TwoSlabsOrderedBySize) {
  // The smaller block comes first in index order; the larger one gets id 0.
  const Scene s = blocks_in_gas({{3, 3.0}, {4, 14.0}}, 30, 150, 37);
  const Pipeline p(s.frame);
  ASSERT_EQ(p.clusters.count(), 2u);
  EXPECT_GT(p.clusters.sizes()[0], p.clusters.sizes()[1]);
  for (std::size_t i = 0; i < s.frame.size(); ++i)
    if (p.connection.solid()[i]) {
      EXPECT_EQ(p.clusters.ids()[i], s.block[i] == 1 ? 0 : 1);
    }
}

TEST(SolidClusters, SameResultWithOneAndTwoThreads) {
  const Scene s = blocks_in_gas({{3, 3.0}, {3, 14.0}}, 30, 150, 41);
  const int threads = omp_get_max_threads();
  omp_set_num_threads(1);
  const Pipeline one(s.frame);
  omp_set_num_threads(2);
  const Pipeline two(s.frame);
  omp_set_num_threads(threads);
  EXPECT_TRUE(std::ranges::equal(one.clusters.ids(), two.clusters.ids()));
  EXPECT_TRUE(std::ranges::equal(one.clusters.sizes(), two.clusters.sizes()));
  EXPECT_EQ(one.clusters.count(), 2u);
}

TEST(SolidClusters, RejectsBadInput) {
  SolidClusters c;
  EXPECT_THROW(c.compute(std::vector<std::uint8_t>(3, 1), from_edges(4, {})), Error);
}

}  // namespace
}  // namespace granvdw
