// Same configuration and seed give the same trajectory, bit for bit, for any
// thread count.
#include <gtest/gtest.h>
#include <omp.h>

#include "fixtures.hpp"
#include "init.hpp"

namespace granvdw {
namespace {

State run_with_threads(int threads) {
  Config c;
  c.box.lx = 40;
  c.box.ly = 10;
  c.system.filling_fraction = 0.25;  // N = 3533, above the serial cut-off
  const Params p = derive(c);
  omp_set_num_threads(threads);
  Simulation sim(c, make_initial_state(c, p).state);
  for (int n = 0; n < 3000; ++n) sim.advance(n % 500 == 0);
  EXPECT_GT(sim.verlet().builds(), 1);
  return sim.state();
}

TEST(Determinism, OneAndTwoThreadsGiveIdenticalTrajectories) {
  const State a = run_with_threads(1), b = run_with_threads(2);
  omp_set_num_threads(omp_get_num_procs());
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a.x[i], b.x[i]) << "particle " << i;
    ASSERT_EQ(a.y[i], b.y[i]);
    ASSERT_EQ(a.z[i], b.z[i]);
    ASSERT_EQ(a.vx[i], b.vx[i]);
    ASSERT_EQ(a.vy[i], b.vy[i]);
    ASSERT_EQ(a.vz[i], b.vz[i]);
    ASSERT_EQ(a.dissipated[i], b.dissipated[i]);
  }
}

}  // namespace
}  // namespace granvdw
