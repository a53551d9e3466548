#include "trajectory_observables.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <numbers>
#include <numeric>

#include "analysis/lattices.hpp"

namespace granvdw {
namespace {

constexpr double kD = 70e-6;

// Two frames of an fcc slab (4 x 4 x 4 cells, walls d beyond the outer
// layers), the second shifted along x by one lattice cell.
struct FccRun : ::testing::Test {
  FccRun() : first(lattice::fcc({4, 4, 4}, kD)), obs(ObservableSettings{}, first) {
    Frame second = first;
    second.step = 5000;
    for (double& x : second.x) x = Box::wrap(x + 0.25 * second.box.lx, second.box.lx);
    FrameAnalysis a;
    a.compute(first);
    obs.add(3, first, a);
    a.compute(second);
    obs.add(4, second, a);
  }
  Frame first;
  TrajectoryObservables obs;
};

TEST_F(FccRun, SeriesHaveOneRowPerFrame) {
  ASSERT_EQ(obs.frames(), 2u);
  EXPECT_EQ(obs.axes()["frame"].values, (std::vector<double>{3, 4}));
  EXPECT_EQ(obs.axes()["step"].values, (std::vector<double>{0, 5000}));
  for (const io::Column& c : obs.series().columns()) EXPECT_EQ(c.values.size(), 2u) << c.name;

  const std::size_t n = first.size();
  const double phi = n * std::numbers::pi / 6 * std::pow(kD, 3) / first.box.volume();
  for (std::size_t k = 0; k < 2; ++k) {
    EXPECT_NEAR(obs.series()["phi"].values[k], phi, 1e-12);
    EXPECT_LT(std::abs(obs.series()["voronoi_residual"].values[k]), 1e-12);
    EXPECT_EQ(obs.series()["cluster_count"].values[k], 1);
    // Every particle, the (001) surface layers included, has xi >= 6.
    EXPECT_EQ(obs.series()["largest_cluster"].values[k], double(n));
    EXPECT_EQ(obs.series()["solid_fraction"].values[k], 1.0);
    // Perfect bulk cells give the dense peak at pi / (3 sqrt 2) = 0.7405,
    // refined within its bin of width 0.01.
    EXPECT_NEAR(obs.series()["phi_pmax"].values[k], 0.7405, 0.005);
  }
  // The mean of Y_lm over the solid particles' bonds is that of the bulk
  // only up to the surface layers, so Q6_solid lies a little below 0.575.
  EXPECT_NEAR(obs.series()["Q6_solid"].values[0], 0.575, 0.05);
  EXPECT_EQ(obs.series()["Q6_solid"].values[0], obs.series()["Q6"].values[0]);
}

TEST_F(FccRun, DistributionsCountEveryParticleEachFrame) {
  const std::size_t n = first.size();
  for (const Distribution& d : obs.distributions()) {
    ASSERT_EQ(d.frames.size(), 2u) << d.name;
    std::uint64_t total = 0;
    for (const BinCounts& f : d.frames) {
      EXPECT_EQ(f.in_range() + f.underflow + f.overflow, n) << d.name;
      total += f.in_range();
    }
    EXPECT_EQ(d.histogram.counts().in_range(), total) << d.name;
    EXPECT_EQ(d.histogram.frames(), 2u);
  }
  // Z: 12 for all but the two (001) surface layers (32 each, 8 neighbours).
  const BinCounts& z = obs.distribution("Z").frames[0];
  EXPECT_EQ(z.bins[12], n - 64);
  EXPECT_EQ(z.bins[8], 64u);
  EXPECT_NEAR(*obs.phi_pmax(), 0.7405, 0.005);
}

TEST_F(FccRun, RdfPeaksAtContactAndProfilesAverage) {
  const std::vector<double> r = obs.rdf().r(), g = obs.rdf().g();
  const auto peak = std::max_element(g.begin(), g.end()) - g.begin();
  EXPECT_NEAR(r[peak], kD, obs.rdf().r_max() / 200);
  EXPECT_EQ(obs.rdf().frames(), 2u);
  EXPECT_EQ(obs.profile_x().frames(), 2u);
  const auto& c = obs.profile_z().counts();
  EXPECT_EQ(std::accumulate(c.begin(), c.end(), std::uint64_t{0}), 2 * first.size());
}

}  // namespace
}  // namespace granvdw
