// The runtime guard and the checkpoint check: what they accept, what they
// refuse, and that they name the particle by its original id.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "checkpoint.hpp"
#include "fixtures.hpp"
#include "granvdw/error.hpp"
#include "guard.hpp"

namespace granvdw {
namespace {

TEST(Guard, NamesTheNonFiniteParticleByItsId) {
  State s = test::particles(4);
  s.id = {2, 0, 3, 1};
  EXPECT_FALSE(non_finite_particle(s));
  s.vz[2] = std::numeric_limits<double>::quiet_NaN();
  const auto bad = non_finite_particle(s);
  ASSERT_TRUE(bad);
  EXPECT_EQ(*bad, "particle 3 has a non-finite vz");
}

std::optional<std::string> fault_at_overlap(double overlap_d) {
  const Config c = test::isolated();
  const Params p = derive(c);
  Simulation sim(c, test::head_on_pair(p, -overlap_d * p.particles.d, 0.0));
  sim.compute(true);
  return find_fault(sim);
}

TEST(Guard, OverlapBoundIsAQuarterDiameter) {
  EXPECT_FALSE(fault_at_overlap(0.2));
  const auto bad = fault_at_overlap(0.3);
  ASSERT_TRUE(bad);
  EXPECT_NE(bad->find("particles 0 and 1 overlap by 0.3 d"), std::string::npos) << *bad;
}

Checkpoint at_rest(const Params& p, std::size_t n) {
  Checkpoint c;
  c.state = test::particles(n);
  for (std::size_t i = 0; i < n; ++i) {
    c.state.x[i] = (static_cast<double>(i) + 0.5) * p.slab.lx / static_cast<double>(n);
    c.state.y[i] = 0.5 * p.slab.ly;
    c.state.z[i] = 0.5 * p.slab.L;
  }
  c.ref_x = c.state.x;
  c.ref_y = c.state.y;
  c.ref_z = c.state.z;
  return c;
}

TEST(CheckpointCheck, WallToleranceIsTheOverlapBound) {
  const Params p = derive(test::isolated());
  Checkpoint c = at_rest(p, 3);
  EXPECT_NO_THROW(validate_checkpoint("c", c, p, 10));
  c.state.z[1] = (0.5 - 0.24) * p.particles.d;  // 0.24 d into the bottom wall
  EXPECT_NO_THROW(validate_checkpoint("c", c, p, 10));
  c.state.z[1] = (0.5 - 0.26) * p.particles.d;
  EXPECT_THROW(validate_checkpoint("c", c, p, 10), Error);
}

TEST(CheckpointCheck, IdsMustBeAPermutation) {
  const Params p = derive(test::isolated());
  Checkpoint c = at_rest(p, 3);
  c.state.id = {2, 0, 2};
  try {
    validate_checkpoint("run.h5.ckpt", c, p, 10);
    FAIL() << "a duplicate id was accepted";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(),
                 "run.h5.ckpt: particle id 2 appears twice (slots 0 and 2); ids must be a permutation of 0..2");
  }
}

}  // namespace
}  // namespace granvdw
