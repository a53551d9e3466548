// Initial states: no overlaps, the requested particle count, crystals with
// the right local structure.
#include <gtest/gtest.h>

#include <algorithm>

#include "fixtures.hpp"
#include "granvdw/neighbor_list.hpp"
#include "init.hpp"

namespace granvdw {
namespace {

struct Geometry {
  double min_distance;
  std::vector<std::size_t> touching;  // neighbours within 1.02 d, per particle
};
Geometry geometry(const State& s, const Params& p) {
  NeighborList nl;
  const Box box{p.slab.lx, p.slab.ly, 0, p.slab.L};
  build_neighbor_list(s.x, s.y, s.z, box, 1.02 * p.particles.d, nl);
  Geometry g{1e9, {}};
  for (std::size_t i = 0; i < s.size(); ++i) {
    g.touching.push_back(nl.count(i));
    for (std::uint32_t j : nl.of(i)) {
      double dx = s.x[j] - s.x[i], dy = s.y[j] - s.y[i];
      box.minimum_image(dx, dy);
      const double dz = s.z[j] - s.z[i];
      g.min_distance = std::min(g.min_distance, std::sqrt(dx * dx + dy * dy + dz * dz));
    }
  }
  return g;
}

TEST(Init, RandomGasHasNoOverlapsAndStaysBetweenTheWalls) {
  Config c;
  c.box.lx = 30;
  c.box.ly = 10;
  c.system.filling_fraction = 0.30;
  const Params p = derive(c);
  const State s = make_initial_state(c, p).state;
  ASSERT_EQ(static_cast<std::int64_t>(s.size()), p.system.n);
  EXPECT_GE(geometry(s, p).min_distance, p.particles.d);
  for (double z : s.z) {
    EXPECT_GE(z, 0.5 * p.particles.d);
    EXPECT_LE(z, p.slab.L - 0.5 * p.particles.d);
  }
  // Same seed, same state; another seed, another.
  EXPECT_EQ(make_initial_state(c, p).state.x, s.x);
  c.init.seed = 2;
  EXPECT_NE(make_initial_state(c, p).state.x, s.x);
}

class CrystalInit : public ::testing::TestWithParam<Lattice> {};

TEST_P(CrystalInit, ClosePackedWithoutOverlaps) {
  Config c;
  c.box.lx = 40;
  c.box.ly = 10;
  c.init.mode = InitMode::crystal;
  c.init.lattice = GetParam();
  c.init.crystal_fraction = 0.6;
  c.system.filling_fraction = 0.2;
  const Params p = derive(c);
  const State s = make_initial_state(c, p).state;
  const Geometry g = geometry(s, p);
  EXPECT_GE(g.min_distance / p.particles.d, 1 - 1e-9) << g.min_distance / p.particles.d - 1;
  // Inside the crystal every particle has 12 touching neighbours.
  const std::size_t crystal = static_cast<std::size_t>(std::llround(0.6 * p.system.n));
  const std::size_t twelve = std::count(g.touching.begin(), g.touching.begin() + crystal, 12u);
  EXPECT_GT(twelve, crystal / 3) << "too few bulk particles with 12 neighbours";
  EXPECT_EQ(*std::max_element(g.touching.begin(), g.touching.end()), 12u);
}

INSTANTIATE_TEST_SUITE_P(Lattices, CrystalInit, ::testing::Values(Lattice::fcc, Lattice::hcp));

}  // namespace
}  // namespace granvdw
