// Google Benchmark of the simulator's kernels on the thesis system
// (160 d x 20 d x 18.5 d, phi = 0.16, N = 18090), counters in particle-steps/s:
// force pass, neighbour-list build (of particles in cell order), and a whole
// step.
// States: the random gas, and a crystal plug (half of N, fcc) plus gas, the
// densest contact load a PC-G state puts on the kernels. Not a test: run
// build/bench/sim/bench_sim_kernels [--benchmark_filter=...].
#include <benchmark/benchmark.h>
#include <omp.h>

#include "cell_order.hpp"
#include "granvdw/config.hpp"
#include "init.hpp"
#include "simulation.hpp"

namespace granvdw {
namespace {

Config thesis(bool crystal) {
  Config c;  // the thesis defaults
  if (crystal) {
    c.init.mode = InitMode::crystal;
    c.init.crystal_fraction = 0.5;
  }
  return c;
}

// A simulation a few hundred steps in, so that lists and contacts are settled.
Simulation settled(bool crystal) {
  const Config c = thesis(crystal);
  Simulation sim(c, make_initial_state(c, derive(c)).state);
  for (int n = 0; n < 200; ++n) sim.advance();
  return sim;
}

void set_rate(benchmark::State& st, std::size_t particles) {
  st.counters["particle_steps_per_s"] = benchmark::Counter(
      static_cast<double>(st.iterations()) * static_cast<double>(particles), benchmark::Counter::kIsRate);
}

void BM_Step(benchmark::State& st) {
  omp_set_num_threads(static_cast<int>(st.range(1)));
  Simulation sim = settled(st.range(0) != 0);
  for (auto _ : st) sim.advance();
  set_rate(st, sim.state().size());
}

void BM_Forces(benchmark::State& st) {
  omp_set_num_threads(static_cast<int>(st.range(1)));
  Simulation sim = settled(st.range(0) != 0);
  for (auto _ : st) sim.compute(false);  // the same configuration every time
  set_rate(st, sim.state().size());
}

// The state as the simulation's list build sees it: sorted in the list's
// cell order just before.
State in_cell_order(const Simulation& sim) {
  State s = sim.state();
  CellOrder cells;
  cells.compute(s.x, s.y, s.z, sim.box(), sim.verlet().reach());
  s.reorder(cells.order());
  return s;
}

// A list build as the simulation runs it: the cells, then the list.
void BM_ListBuild(benchmark::State& st) {
  omp_set_num_threads(static_cast<int>(st.range(1)));
  const Simulation sim = settled(st.range(0) != 0);
  const Box b = sim.box();
  const State s = in_cell_order(sim);
  VerletList list = sim.verlet();
  for (auto _ : st) {
    CellOrder cells;
    cells.compute(s.x, s.y, s.z, b, list.reach());
    list.build(s, b, cells);
  }
  set_rate(st, s.size());
}

// The half list alone, from the cell order's runs and, as its peer, from
// the common cell grid (the same list).
void BM_HalfList(benchmark::State& st) {
  omp_set_num_threads(static_cast<int>(st.range(1)));
  const Simulation sim = settled(st.range(0) != 0);
  const Box b = sim.box();
  const State s = in_cell_order(sim);
  const double reach = sim.verlet().reach();
  NeighborList list;
  for (auto _ : st) {
    CellOrder cells;
    cells.compute(s.x, s.y, s.z, b, reach);
    cells.build_half_list(s.x, s.y, s.z, list);
  }
  set_rate(st, s.size());
}

void BM_HalfListCellGrid(benchmark::State& st) {
  omp_set_num_threads(static_cast<int>(st.range(1)));
  const Simulation sim = settled(st.range(0) != 0);
  const State s = in_cell_order(sim);
  NeighborList list;
  for (auto _ : st) build_half_neighbor_list(s.x, s.y, s.z, sim.box(), sim.verlet().reach(), list);
  set_rate(st, s.size());
}

// Args: {crystal plug?, threads}
#define GRANVDW_ARGS ->ArgNames({"plug", "threads"})->Args({0, 1})->Args({0, 2})->Args({1, 1})->Args({1, 2})->UseRealTime()
BENCHMARK(BM_Step) GRANVDW_ARGS;
BENCHMARK(BM_Forces) GRANVDW_ARGS;
BENCHMARK(BM_ListBuild) GRANVDW_ARGS;
BENCHMARK(BM_HalfList) GRANVDW_ARGS;
BENCHMARK(BM_HalfListCellGrid) GRANVDW_ARGS;

}  // namespace
}  // namespace granvdw

BENCHMARK_MAIN();
