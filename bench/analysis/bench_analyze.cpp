// Frames per second of granvdw-analyze's per-frame work on one snapshot of
// the thesis box (160 d x 20 d x 18.5 d, phi = 0.16, N = 18090), per
// observable family and in total, with 1 and 2 OpenMP threads.
//
// The snapshot is a plug-and-gas state like the thesis' coexistence phases:
// a jittered fcc plug (phi_loc ~ 0.72) filling the slab over 29 d of x, and
// a uniform non-overlapping gas (phi ~ 0.03) elsewhere. Set
// GRANVDW_BENCH_FRAME=RUN.h5 to time the last frame of a real trajectory
// instead.
#include <benchmark/benchmark.h>
#include <omp.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <vector>

#include "density/profile.hpp"
#include "density/rdf.hpp"
#include "frame.hpp"
#include "granvdw/h5md_reader.hpp"
#include "granvdw/neighbor_list.hpp"
#include "pipeline.hpp"
#include "trajectory_observables.hpp"

namespace granvdw {
namespace {

constexpr double kD = 70e-6;
constexpr std::size_t kN = 18090;

Frame plug_and_gas() {
  Frame f;
  f.diameter = kD;
  f.box = {160 * kD, 20 * kD, 0, 18.5 * kD};
  std::mt19937_64 rng(2018);
  std::uniform_real_distribution<double> u(0, 1);

  // fcc plug, nearest neighbours at 0.995 d, jittered by up to 0.02 d so
  // that no four sites are cospherical (as in any real packing).
  const double a = 0.995 * kD * std::sqrt(2.0), x0 = 65.5 * kD, x1 = 94.5 * kD;
  const double basis[4][3] = {{0, 0, 0}, {0.5, 0.5, 0}, {0.5, 0, 0.5}, {0, 0.5, 0.5}};
  for (int iz = 0;; ++iz) {
    if (0.5 * kD + iz * a > f.box.zhi - 0.5 * kD) break;
    for (int iy = 0; (iy + 1) * a <= f.box.ly; ++iy)
      for (int ix = 0; x0 + (ix + 1) * a <= x1; ++ix)
        for (const auto& b : basis) {
          const double z = 0.5 * kD + (iz + b[2]) * a;
          if (z > f.box.zhi - 0.5 * kD) continue;
          f.x.push_back(x0 + (ix + b[0]) * a + 0.02 * kD * (u(rng) - 0.5));
          f.y.push_back((iy + b[1]) * a + 0.02 * kD * (u(rng) - 0.5));
          f.z.push_back(z + 0.02 * kD * (u(rng) - 0.5));
        }
  }

  // Gas outside the plug, no overlaps: rejection against a grid of d cells.
  const int nx = 160, ny = 20, nz = 19;
  std::vector<std::vector<std::size_t>> grid(nx * ny * nz);
  const auto cell = [&](double x, double y, double z, int& cx, int& cy, int& cz) {
    cx = std::min(nx - 1, static_cast<int>(x / kD));
    cy = std::min(ny - 1, static_cast<int>(y / kD));
    cz = std::min(nz - 1, static_cast<int>(z / kD));
  };
  const auto insert = [&](std::size_t i) {
    int cx, cy, cz;
    cell(f.x[i], f.y[i], f.z[i], cx, cy, cz);
    grid[(cz * ny + cy) * nx + cx].push_back(i);
  };
  for (std::size_t i = 0; i < f.size(); ++i) insert(i);
  while (f.size() < kN) {
    const double x = Box::wrap(x1 + 0.5 * kD + u(rng) * (f.box.lx - (x1 - x0) - kD), f.box.lx);
    const double y = u(rng) * f.box.ly, z = (0.5 + u(rng) * 17.5) * kD;
    int cx, cy, cz;
    cell(x, y, z, cx, cy, cz);
    bool free = true;
    for (int dz = -1; dz <= 1 && free; ++dz)
      for (int dy = -1; dy <= 1 && free; ++dy)
        for (int dx = -1; dx <= 1 && free; ++dx) {
          const int z2 = cz + dz;
          if (z2 < 0 || z2 >= nz) continue;
          for (std::size_t j : grid[(z2 * ny + (cy + dy + ny) % ny) * nx + (cx + dx + nx) % nx]) {
            double ddx = f.x[j] - x, ddy = f.y[j] - y;
            f.box.minimum_image(ddx, ddy);
            const double ddz = f.z[j] - z;
            if (ddx * ddx + ddy * ddy + ddz * ddz < kD * kD) free = false;
          }
        }
    if (!free) continue;
    f.x.push_back(x);
    f.y.push_back(y);
    f.z.push_back(z);
    insert(f.size() - 1);
  }
  return f;
}

const Frame& snapshot() {
  static const Frame frame = [] {
    if (const char* path = std::getenv("GRANVDW_BENCH_FRAME")) {
      const H5mdReader reader(path);
      const double d = reader.diameter().value_or(kD);
      return load_frame(reader, reader.n_frames() - 1, d);
    }
    return plug_and_gas();
  }();
  return frame;
}

void setup(benchmark::State& state) {
  omp_set_num_threads(static_cast<int>(state.range(0)));
  state.counters["particles"] = static_cast<double>(snapshot().size());
}

void finish(benchmark::State& state) {
  state.counters["frames/s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

void BM_Neighbors(benchmark::State& state) {
  setup(state);
  const Frame& f = snapshot();
  NeighborList nl;
  for (auto _ : state) {
    build_neighbor_list(f.x, f.y, f.z, f.box, 1.01 * f.diameter, nl);
    benchmark::DoNotOptimize(nl.index.data());
  }
  finish(state);
}

void BM_SteinhardtXiClusters(benchmark::State& state) {
  setup(state);
  const Frame& f = snapshot();
  NeighborList nl;
  build_neighbor_list(f.x, f.y, f.z, f.box, 1.01 * f.diameter, nl);
  Steinhardt order({4, 6});
  ConnectionNumber connection;
  SolidClusters clusters;
  for (auto _ : state) {
    order.compute(f, nl);
    connection.compute(order, nl);
    clusters.compute(connection.solid(), nl);
    benchmark::DoNotOptimize(clusters.count());
  }
  finish(state);
}

void BM_Voronoi(benchmark::State& state) {
  setup(state);
  const Frame& f = snapshot();
  VoronoiVolumes voronoi;
  for (auto _ : state) {
    voronoi.compute(f);
    benchmark::DoNotOptimize(voronoi.total_volume());
  }
  state.counters["margin/d"] = voronoi.margin() / f.diameter;
  finish(state);
}

void BM_RdfProfiles(benchmark::State& state) {
  setup(state);
  const Frame& f = snapshot();
  // 5 d, or less in a narrow box (the range must stay below half the edges).
  RadialDistribution rdf(std::min(5 * f.diameter, 0.49 * std::min(f.box.lx, f.box.ly)), 200);
  DensityProfile x(ProfileAxis::x, 160), z(ProfileAxis::z, 74);
  for (auto _ : state) {
    rdf.compute(f);
    x.compute(f);
    z.compute(f);
    benchmark::DoNotOptimize(rdf.pair_counts().data());
  }
  finish(state);
}

// Everything `granvdw-analyze observables` does per frame, file I/O aside.
void BM_FullFrame(benchmark::State& state) {
  setup(state);
  const Frame& f = snapshot();
  FrameAnalysis analysis;
  TrajectoryObservables obs(ObservableSettings{}, f);
  for (auto _ : state) {
    analysis.compute(f);
    obs.add(0, f, analysis);
  }
  state.counters["solid"] = obs.series()["solid_fraction"].values.back();
  state.counters["phi_pmax"] = obs.series()["phi_pmax"].values.back();
  finish(state);
}

void threads(benchmark::internal::Benchmark* b) {
  b->ArgName("threads")->Arg(1)->Arg(2)->UseRealTime()->Unit(benchmark::kMillisecond);
}
BENCHMARK(BM_Neighbors)->Apply(threads);
BENCHMARK(BM_SteinhardtXiClusters)->Apply(threads);
BENCHMARK(BM_Voronoi)->Apply(threads);
BENCHMARK(BM_RdfProfiles)->Apply(threads);
BENCHMARK(BM_FullFrame)->Apply(threads);

}  // namespace
}  // namespace granvdw

BENCHMARK_MAIN();
