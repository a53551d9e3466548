// The shared neighbour search against a brute-force all-pairs search.
#include <gtest/gtest.h>

#include <random>
#include <set>

#include "granvdw/neighbor_list.hpp"

namespace granvdw {
namespace {

void check_against_brute_force(double lx, double ly, double lz, std::size_t n, double rc, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> ux(0, lx), uy(0, ly), uz(0, lz);
  std::vector<double> x(n), y(n), z(n);
  for (std::size_t i = 0; i < n; ++i) {
    x[i] = ux(rng);
    y[i] = uy(rng);
    z[i] = uz(rng);
  }
  const Box box{lx, ly, 0, lz};
  NeighborList nl;
  build_neighbor_list(x, y, z, box, rc, nl);
  std::size_t pairs = 0;
  for (std::size_t i = 0; i < n; ++i) {
    std::set<std::uint32_t> expected;
    for (std::size_t j = 0; j < n; ++j) {
      if (j == i) continue;
      double dx = x[j] - x[i], dy = y[j] - y[i];
      box.minimum_image(dx, dy);
      const double dz = z[j] - z[i];
      if (dx * dx + dy * dy + dz * dz < rc * rc) expected.insert(static_cast<std::uint32_t>(j));
    }
    const auto row = nl.of(i);
    ASSERT_EQ(std::vector<std::uint32_t>(row.begin(), row.end()),
              std::vector<std::uint32_t>(expected.begin(), expected.end()))
        << "particle " << i;
    pairs += row.size();
  }
  EXPECT_GT(pairs, 0u);
}

TEST(NeighborList, MatchesBruteForce) { check_against_brute_force(10, 8, 6, 800, 1.3, 1); }
TEST(NeighborList, MatchesBruteForceWithTwoCellsAcross) { check_against_brute_force(3, 2.7, 4, 200, 1.3, 2); }
TEST(NeighborList, MatchesBruteForceWithOneCellAcross) { check_against_brute_force(2.7, 2.7, 3, 100, 1.3, 3); }

}  // namespace
}  // namespace granvdw
