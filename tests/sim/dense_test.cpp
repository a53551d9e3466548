// The kernels of dense chunks (a plug: most slots near contact, many terms
// per row) give the forces of the sparse path, bit for bit: the same
// trajectory whichever chunks take them, on 1 and 2 threads. The fused sweep
// has its own, the same for any thread count.
#include <gtest/gtest.h>
#include <omp.h>

#include "init.hpp"
#include "simulation.hpp"
#include "verlet_list.hpp"

namespace granvdw {
namespace {

State run_plug(int threads, double dense_share, double row_sum_terms, double sweep_share = 2.0,
               int measure_every = 100) {
  Config c;
  c.box.lx = 40;
  c.box.ly = 10;
  c.system.filling_fraction = 0.25;  // N = 3533, above the serial cut-off
  c.init.mode = InitMode::crystal;
  c.init.lattice = Lattice::fcc;
  c.init.crystal_fraction = 0.8;
  const Params p = derive(c);
  omp_set_num_threads(threads);
  Simulation sim(c, make_initial_state(c, p).state);
  sim.set_dense_kernels(dense_share, row_sum_terms);
  sim.set_sweep_share(sweep_share);
  for (int n = 0; n < 600; ++n) sim.advance(n % measure_every == 0);
  EXPECT_GT(sim.thermo().pair_contacts, 1000);
  return sim.state();
}

void expect_identical(const State& a, const State& b) {
  ASSERT_EQ(a.size(), b.size());
  const auto fa = a.fields(), fb = b.fields();
  for (std::size_t f = 0; f < fa.size(); ++f)
    for (std::size_t i = 0; i < a.size(); ++i) ASSERT_EQ((*fa[f])[i], (*fb[f])[i]) << "field " << f << " particle " << i;
}

TEST(DenseKernels, GiveTheSparsePathsTrajectory) {
  const State sparse = run_plug(1, 2.0, 1e9), dense = run_plug(1, 0.0, 0.0), chosen = run_plug(2, 0.5, 8.0);
  omp_set_num_threads(omp_get_num_procs());
  expect_identical(sparse, dense);
  expect_identical(sparse, chosen);
}

// The sweep adds each particle's terms in another order (reactions first),
// so its trajectory is its own: the same on 1, 2 and 3 threads, however
// often steps are measured.
TEST(DenseKernels, TheSweepsTrajectoryIsTheSameForAnyThreadCount) {
  const State swept = run_plug(1, 2.0, 1e9, 0.0), halves = run_plug(2, 2.0, 1e9, 0.0);
  const State thirds = run_plug(3, 2.0, 1e9, 0.0), measured = run_plug(2, 2.0, 1e9, 0.0, 7);
  omp_set_num_threads(omp_get_num_procs());
  expect_identical(swept, halves);
  expect_identical(swept, thirds);
  expect_identical(swept, measured);
}

// The default choice takes the sweep in this plug; without it the
// trajectory rounds otherwise, so the test above compares sweeps.
TEST(DenseKernels, ThePlugTakesTheSweep) {
  const State chosen = run_plug(1, 0.5, 8.0, 0.5), swept = run_plug(1, 2.0, 1e9, 0.0);
  const State sparse = run_plug(1, 2.0, 1e9);
  omp_set_num_threads(omp_get_num_procs());
  expect_identical(chosen, swept);
  EXPECT_NE(swept.x, sparse.x);
}

// A plug's list sweeps and numbers no force terms (the sweep sums in its
// own order: no memory for them); asked for the two passes, it numbers
// every slot and reaction once, plus the rows' wall terms.
TEST(DenseKernels, ASweepingListNumbersNoTerms) {
  Config c;
  c.box.lx = 20;
  c.box.ly = 10;
  c.init.mode = InitMode::crystal;
  c.init.crystal_fraction = 0.8;
  const Params p = derive(c);
  const State s = make_initial_state(c, p).state;
  const double d = p.particles.d;
  VerletList vl(1.25 * d, 0.1 * d, 1.01 * d);
  vl.build_from(s.x, s.y, s.z, Box{p.slab.lx, p.slab.ly, 0, p.slab.L});
  ASSERT_TRUE(vl.sweeps());
  EXPECT_TRUE(vl.terms().index.empty());
  EXPECT_FALSE(vl.wall_rows().empty());
  vl.set_sweep_share(2.0);
  ASSERT_FALSE(vl.sweeps());
  EXPECT_EQ(vl.terms().index.size(), 2 * vl.pairs().index.size() + vl.wall_rows().size());
}

}  // namespace
}  // namespace granvdw
