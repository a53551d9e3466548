// The kernels of dense chunks (a plug: most slots near contact, many terms
// per row) and the fused sweep give the forces of the sparse path, bit for
// bit: the same trajectory whichever chunks take them, on 1 and 2 threads.
#include <gtest/gtest.h>
#include <omp.h>

#include "init.hpp"
#include "simulation.hpp"

namespace granvdw {
namespace {

State run_plug(int threads, double dense_share, double row_sum_terms, double sweep_share = 2.0) {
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
  for (int n = 0; n < 600; ++n) sim.advance(n % 100 == 0);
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

TEST(DenseKernels, TheSweepGivesTheSparsePathsTrajectory) {
  const State sparse = run_plug(1, 2.0, 1e9), swept = run_plug(1, 2.0, 1e9, 0.0);
  const State halves = run_plug(2, 2.0, 1e9, 0.0), thirds = run_plug(3, 2.0, 1e9, 0.0);
  omp_set_num_threads(omp_get_num_procs());
  expect_identical(sparse, swept);
  expect_identical(sparse, halves);
  expect_identical(sparse, thirds);
}

}  // namespace
}  // namespace granvdw
