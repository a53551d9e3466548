// The classifier on synthetic configurations of every phase (packings.hpp),
// and the decision arithmetic on handmade evidence.
#include "phase/phase_classifier.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>
#include <vector>

#include "analysis/lattices.hpp"
#include "analysis/phase/packings.hpp"
#include "phase/phase_evidence.hpp"
#include "pipeline.hpp"

namespace granvdw {
namespace {

constexpr double kD = 70e-6;

// Particles of diameter kD filling `phi` of a volume of lx ly lz diameters^3.
std::size_t count(double phi, double lx, double ly, double lz) {
  return static_cast<std::size_t>(packing::volume_fraction_count(phi, lx * ly * lz * kD * kD * kD, kD));
}

// A box of lx x ly x lz diameters (walls at z = 0 and lz) with a jammed
// random packing at phi over x0 <= x < x1 (all of x where both are 0) and
// below the height h, all in diameters.
Frame jammed_box(double lx, double ly, double lz, double x0, double x1, double h, double phi, std::uint64_t seed) {
  Frame f;
  f.diameter = kD;
  f.box = {lx * kD, ly * kD, 0, lz * kD};
  packing::add_jammed(f, {x0 * kD, x1 * kD, 0, h * kD}, count(phi, x1 > x0 ? x1 - x0 : lx, ly, h), seed);
  return f;
}

struct Result {
  Evidence evidence;
  Phase phase;
  double margin;
  std::string nearest;
};

Result classify(const std::vector<Frame>& frames, const PhaseThresholds& t = {}) {
  FrameAnalysis analysis;
  PhaseEvidence evidence(t);
  for (const Frame& f : frames) {
    analysis.compute(f);
    evidence.accumulate(f, analysis);
  }
  PhaseClassifier c(t);
  const Evidence e = evidence.evidence();
  c.compute(e);
  std::printf(
      "  %s margin %.3f (%s): isolated %.3f gas_phi %.4f dense %.3f phi_pmax %.3f (all %.3f) q6 hcp %.3f/%.2f "
      "fcc %.3f/%.2f Z dense %.2f z12 %.3f xtal %.3f | g(r) min %.2f d: Z %.2f width %.2f, 2nd peak %.3f | "
      "clusters %.1f largest %.0f xi12 %.1f largest %.0f | x amp %.3f (noise %.3f) wave %.3f two-peak %.2f | "
      "plug x %.2f (%d) z %.2f (%d)\n",
      to_string(c.phase()), c.margin(), c.nearest().quantity.c_str(), e.isolated_fraction, e.gas_phi, e.dense_fraction,
      e.phi_pmax, e.phi_pmax_all, e.q6_hcp.weight, e.q6_hcp.sharpness, e.q6_fcc.weight, e.q6_fcc.sharpness, e.z_dense,
      e.z12_fraction, e.crystalline_fraction, e.shell.r_min, e.shell.z_mean, e.shell.z_width, e.shell.second_peak,
      e.solid_clusters, e.largest_solid_cluster, e.xi12_clusters, e.largest_xi12_cluster, e.x_amplitude, e.x_noise,
      e.wave_amplitude, e.two_peak_frames, e.plug.x.amplitude, e.plug.x.swings, e.plug.z.amplitude, e.plug.z.swings);
  return {e, c.phase(), c.margin(), c.nearest().quantity};
}

// A plug of 1400 fcc (10 x 7 x 5 cells, 14.1 d long) or 1728 hcp (12 x 6 x 6)
// particles between the walls of a 40 d box, 10 d wide, gas at phi ~ 0.03
// beside it. The jitter of 0.004 d breaks the lattice's symmetry but no bond
// at r_c = 1.01 d: the particles of a cohesive crystal sit at contact.
// (Boxes narrower than 10 d leave the Voronoi cells of the gas too large for
// the periodic images.)
Frame crystal_plus_gas(bool fcc, std::uint64_t seed) {
  Frame f = packing::crystal_plug(fcc ? lattice::fcc({10, 7, 5}, kD) : lattice::hcp({12, 6, 6}, kD), 40 * kD);
  const double xmax = *std::max_element(f.x.begin(), f.x.end());
  std::mt19937_64 rng(seed);
  packing::jitter(f, 0.004 * kD, rng);
  const packing::Region gas{xmax + kD, f.box.lx - kD, f.box.zlo, f.box.zhi};
  const double v = (gas.x1 - gas.x0) * f.box.ly * f.box.lz();
  packing::add_gas(f, gas, static_cast<std::size_t>(packing::volume_fraction_count(0.03, v, kD)), rng);
  return f;
}

// The RCP counterpart: a jammed random plug (phi 0.65) of 14 d in a 40 d box.
Frame rcp_plus_gas(std::uint64_t seed) {
  Frame f = jammed_box(40, 10, 7, 0, 14, 7, 0.65, seed);
  std::mt19937_64 rng(seed);
  const packing::Region gas{15 * kD, 39 * kD, f.box.zlo, f.box.zhi};
  packing::add_gas(f, gas, count(0.03, 24, 10, 7), rng);
  return f;
}

// Margins: the PC-G decision asks phi_pmax >= 0.69, so a perfect crystal's
// 0.74 stands 7% above it (the whole step from random close packing to a
// crystal is 15%); the packings' 0.66 stand 14% above packed_phi_min 0.58.
TEST(PhaseSynthetic, FccPlugPlusGasIsPcG) {
  const Frame f = crystal_plus_gas(true, 1);
  const Result r = classify({f, crystal_plus_gas(true, 2)});
  EXPECT_EQ(r.phase, Phase::pc_gas);
  EXPECT_GT(r.margin, 0.05);
  EXPECT_GT(r.evidence.q6_fcc.weight, 0.9);  // the sharp fcc peak at 0.575
  EXPECT_GT(r.evidence.q6_fcc.sharpness, 0.9);
  EXPECT_LT(r.evidence.q6_hcp.weight, 0.05);
  EXPECT_GT(r.evidence.z12_fraction, 0.5);
  // The gas is the particles placed beside the plug: no neighbour each.
  EXPECT_DOUBLE_EQ(r.evidence.isolated_fraction, (f.size() - 1400.0) / f.size());
  EXPECT_NEAR(r.evidence.gas_phi, 0.03, 0.005);
  EXPECT_NEAR(r.evidence.phi_pmax, 0.7405, 0.01);
  EXPECT_GT(r.evidence.fcc_fraction, 0.9);
  // The gas is exactly the particles placed beside the plug; the plug is
  // one solid cluster.
  EXPECT_DOUBLE_EQ(r.evidence.gas_fraction, (f.size() - 1400.0) / f.size());
  EXPECT_GT(r.evidence.largest_solid_cluster, 1300);
}

TEST(PhaseSynthetic, HcpPlugPlusGasIsPcG) {
  const Result r = classify({crystal_plus_gas(false, 1), crystal_plus_gas(false, 2)});
  EXPECT_EQ(r.phase, Phase::pc_gas);
  EXPECT_GT(r.margin, 0.05);
  EXPECT_GT(r.evidence.hcp_fraction, 0.7);
  EXPECT_GT(r.evidence.q6_hcp.weight, 0.6);  // the sharp hcp peak at 0.485
  EXPECT_GT(r.evidence.q6_hcp.sharpness, 0.9);
  // Z to the first minimum of g(r): the empty gap after the contact shell
  // puts it at ~1.05 d, so the crystal's 12 neighbours are all there is.
  EXPECT_LT(r.evidence.shell.r_min, 1.1);
  EXPECT_GT(r.evidence.shell.second_peak, 1);
}

TEST(PhaseSynthetic, RandomClosePackedPlugPlusGasIsRcpG) {
  const Result r = classify({rcp_plus_gas(1)});
  EXPECT_EQ(r.phase, Phase::rcp_gas);
  EXPECT_GT(r.margin, 0.1);
  EXPECT_NEAR(r.evidence.phi_pmax, 0.66, 0.03);
  EXPECT_LT(r.evidence.crystalline_fraction, 0.15);
  EXPECT_GT(r.evidence.z_dense, 6.5);       // thesis: Z peak 7-9
  EXPECT_LT(r.evidence.q6_sharpness, 0.3);  // a broad q6 distribution
  EXPECT_LT(r.evidence.z12_fraction, 0.05);
  // Z to the first minimum of g(r) counts beyond the contacts.
  EXPECT_GT(r.evidence.shell.r_min, 1.15);
  EXPECT_GT(r.evidence.shell.z_dense, r.evidence.z_dense + 1);
}

TEST(PhaseSynthetic, SpanningAggregateIsCluster) {
  const Result r = classify({jammed_box(20, 10, 9, 0, 0, 5, 0.65, 3)});
  EXPECT_EQ(r.phase, Phase::cluster);
  EXPECT_GT(r.margin, 0.1);
  EXPECT_GT(r.evidence.largest_aggregate, 0.99);
  EXPECT_NEAR(r.evidence.phi_pmax, 0.66, 0.03);  // random close packing inside
}

// The A = 0.36 d state of the reduced-box validation runs: one aggregate in
// the 40 d x 10 d x 18.5 d box and no gas at all, so that the Voronoi cells
// of its surface reach beyond the 10 d box width.
TEST(PhaseSynthetic, LoneAggregateInTheReducedBoxIsCluster) {
  const Result r = classify({jammed_box(40, 10, 18.5, 12, 24, 6, 0.65, 5)});
  EXPECT_EQ(r.phase, Phase::cluster);
  EXPECT_GT(r.margin, 0.1);
  EXPECT_EQ(r.evidence.gas_fraction, 0);
  EXPECT_EQ(r.evidence.gas_phi, 0);
}

TEST(PhaseSynthetic, UniformGasIsHomogeneousGas) {
  std::vector<Frame> frames;
  std::mt19937_64 rng(4);
  for (int k = 0; k < 4; ++k) {
    Frame f;
    f.diameter = kD;
    f.box = {40 * kD, 6 * kD, 0, 7 * kD};
    packing::add_gas(f, {0, 0, 0, 7 * kD}, count(0.05, 40, 6, 7), rng);
    frames.push_back(f);
  }
  const Result r = classify(frames);
  EXPECT_EQ(r.phase, Phase::homogeneous_gas);
  EXPECT_GT(r.margin, 0.3);
}

TEST(PhaseSynthetic, DenseUniformPackingIsHomogeneousLiquid) {
  const double s = 1.03;  // every contact opened to a gap of 0.03 d (packings.hpp, expand)
  Frame f = jammed_box(30 / s, 6 / s, 7 / s, 0, 0, 7 / s, 0.45 * s * s * s, 5);
  packing::expand(f, s);
  const Result r = classify({f});
  EXPECT_EQ(r.phase, Phase::homogeneous_liquid);
  EXPECT_GT(r.margin, 0.1);
}

TEST(PhaseSynthetic, CounterPropagatingPeaksAreTravelingWave) {
  const Result r = classify(packing::wave_frames(true));
  EXPECT_EQ(r.phase, Phase::traveling_wave);
  EXPECT_GT(r.margin, 0.1);
}

TEST(PhaseSynthetic, StandingPeaksAreNoWave) {
  // The same two peaks at rest: two peaks in every frame, no fluctuation.
  const Result r = classify(packing::wave_frames(false));
  EXPECT_NE(r.phase, Phase::traveling_wave);
  EXPECT_DOUBLE_EQ(r.evidence.two_peak_frames, 1.0);
  EXPECT_LT(r.evidence.wave_amplitude, 0.05);
}

}  // namespace
}  // namespace granvdw
