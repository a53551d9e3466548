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
      "  %s margin %.3f (%s): gas %.3f dense %.3f phi_pmax %.3f xtal %.3f fcc %.3f Z gas %.2f dense %.2f mean %.2f "
      "aggregate %.3f solid cluster %.0f x amp %.3f (k=%d, noise %.3f) wave %.3f two-peak frames %.2f\n",
      to_string(c.phase()), c.margin(), c.nearest().quantity.c_str(), e.gas_fraction, e.dense_fraction, e.phi_pmax,
      e.crystalline_fraction, e.fcc_fraction, e.z_gas, e.z_dense, e.z_mean, e.largest_aggregate,
      e.largest_solid_cluster, e.x_amplitude, e.x_mode, e.x_noise, e.wave_amplitude, e.two_peak_frames);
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

TEST(PhaseSynthetic, FccPlugPlusGasIsPcG) {
  const Frame f = crystal_plus_gas(true, 1);
  const Result r = classify({f, crystal_plus_gas(true, 2)});
  EXPECT_EQ(r.phase, Phase::pc_gas);
  EXPECT_GT(r.margin, 0.1);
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
  EXPECT_GT(r.margin, 0.1);
  EXPECT_GT(r.evidence.hcp_fraction, 0.7);
}

TEST(PhaseSynthetic, RandomClosePackedPlugPlusGasIsRcpG) {
  const Result r = classify({rcp_plus_gas(1)});
  EXPECT_EQ(r.phase, Phase::rcp_gas);
  EXPECT_GT(r.margin, 0.1);
  EXPECT_NEAR(r.evidence.phi_pmax, 0.66, 0.03);
  EXPECT_LT(r.evidence.crystalline_fraction, 0.15);
  EXPECT_GT(r.evidence.z_dense, 6.5);  // thesis: Z peak 7-9
}

TEST(PhaseSynthetic, SpanningAggregateIsCluster) {
  const Result r = classify({jammed_box(20, 10, 9, 0, 0, 5, 0.65, 3)});
  EXPECT_EQ(r.phase, Phase::cluster);
  EXPECT_GT(r.margin, 0.5);
  EXPECT_GT(r.evidence.largest_aggregate, 0.99);
  EXPECT_NEAR(r.evidence.phi_pmax, 0.66, 0.03);  // random close packing inside
}

// The A = 0.36 d state of the reduced-box validation runs: one aggregate in
// the 40 d x 10 d x 18.5 d box and no gas at all, so that the Voronoi cells
// of its surface reach beyond the 10 d box width.
TEST(PhaseSynthetic, LoneAggregateInTheReducedBoxIsCluster) {
  const Result r = classify({jammed_box(40, 10, 18.5, 12, 24, 6, 0.65, 5)});
  EXPECT_EQ(r.phase, Phase::cluster);
  EXPECT_GT(r.margin, 0.5);
  EXPECT_EQ(r.evidence.gas_fraction, 0);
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
  const Result r = classify({jammed_box(30, 6, 7, 0, 0, 7, 0.45, 5)});
  EXPECT_EQ(r.phase, Phase::homogeneous_liquid);
  EXPECT_GT(r.margin, 0.1);
}

// Two density peaks running towards each other across the gap and through
// each other (thesis 3.2), uniform in x and y, over a uniform background.
std::vector<Frame> waves(bool moving) {
  std::vector<Frame> frames;
  std::mt19937_64 rng(6);
  std::uniform_real_distribution<double> u(0, 1);
  const double L = 18.5 * kD;
  for (int k = 0; k < 8; ++k) {
    Frame f;
    f.diameter = kD;
    f.box = {40 * kD, 10 * kD, 0, L};
    const double s = moving ? k / 8.0 : 0;
    const double c[3] = {L * (0.2 + 0.6 * s), L * (0.8 - 0.6 * s), -1};
    std::normal_distribution<double> g(0, 0.035 * L);
    for (int i = 0; i < 1200; ++i) {
      f.x.push_back(f.box.lx * u(rng));
      f.y.push_back(f.box.ly * u(rng));
      const double z = c[i % 3] < 0 ? L * u(rng) : c[i % 3] + g(rng);
      f.z.push_back(std::clamp(z, 0.5 * kD, L - 0.5 * kD));
    }
    frames.push_back(f);
  }
  return frames;
}

TEST(PhaseSynthetic, CounterPropagatingPeaksAreTravelingWave) {
  const Result r = classify(waves(true));
  EXPECT_EQ(r.phase, Phase::traveling_wave);
  EXPECT_GT(r.margin, 0.1);
}

TEST(PhaseSynthetic, StandingPeaksAreNoWave) {
  // The same two peaks at rest: two peaks in every frame, no fluctuation.
  const Result r = classify(waves(false));
  EXPECT_NE(r.phase, Phase::traveling_wave);
  EXPECT_DOUBLE_EQ(r.evidence.two_peak_frames, 1.0);
  EXPECT_LT(r.evidence.wave_amplitude, 0.05);
}

// The decision arithmetic on handmade evidence (phase_classifier.hpp).
Evidence plug(double crystalline, double phi_pmax) {
  Evidence e;
  e.frames = 1;
  e.particles = 10000;
  e.gas_fraction = 0.1;
  e.dense_fraction = 0.8;
  e.phi_pmax = phi_pmax;
  e.crystalline_fraction = crystalline;
  e.x_amplitude = 0.6;
  e.x_noise = 0.01;
  return e;
}

TEST(PhaseDecisions, MarginIsTheSmallestRelativeDistance) {
  PhaseClassifier c;
  c.compute(plug(0.4, 0.64));
  EXPECT_EQ(c.phase(), Phase::rcp_gas);
  // cluster? gas (0.03 - 0.1)/0.03 fails; separated? min(2, 7) = 2;
  // packed? (0.64 - 0.58)/0.58; crystalline? (0.4 - 0.5)/0.5 = -0.2.
  ASSERT_EQ(c.decisions().size(), 4u);
  EXPECT_DOUBLE_EQ(c.decisions()[0].robustness, (0.03 - 0.1) / 0.03);
  EXPECT_DOUBLE_EQ(c.decisions()[1].robustness, 2);
  EXPECT_DOUBLE_EQ(c.decisions()[3].robustness, -0.2);
  EXPECT_DOUBLE_EQ(c.margin(), (0.64 - 0.58) / 0.58);
  EXPECT_EQ(c.nearest().quantity, "phi_pmax");
  EXPECT_TRUE(c.remarks().empty());

  c.compute(plug(0.52, 0.70));
  EXPECT_EQ(c.phase(), Phase::pc_gas);
  EXPECT_DOUBLE_EQ(c.margin(), (0.52 - 0.5) / 0.5);
  EXPECT_EQ(c.nearest().quantity, "crystalline_fraction");
}

TEST(PhaseDecisions, NoiseRaisesTheSeparationThreshold) {
  Evidence e = plug(0.9, 0.74);
  e.x_noise = 0.2;  // 4 x 0.2 = 0.8 > 0.6: the modulation is within noise
  PhaseClassifier c;
  c.compute(e);
  EXPECT_EQ(c.phase(), Phase::homogeneous_liquid);  // dense part 0.8 >= 0.5
  EXPECT_EQ(c.decisions()[1].criteria[0].threshold_name, "noise_factor x_noise");
  EXPECT_DOUBLE_EQ(c.decisions()[1].robustness, (0.6 - 0.8) / 0.8);
}

TEST(PhaseDecisions, DisagreeingPhiPmaxIsRemarked) {
  PhaseClassifier c;
  c.compute(plug(0.8, 0.66));
  EXPECT_EQ(c.phase(), Phase::pc_gas);
  ASSERT_EQ(c.remarks().size(), 1u);
  EXPECT_NE(c.remarks()[0].find("0.660"), std::string::npos);
}

TEST(PhaseDecisions, ThresholdsMoveTheLabel) {
  PhaseThresholds t;
  t.crystalline_min = 0.3;
  PhaseClassifier c(t);
  c.compute(plug(0.4, 0.70));
  EXPECT_EQ(c.phase(), Phase::pc_gas);
  t.packed_phi_min = 0.75;
  PhaseClassifier strict(t);
  strict.compute(plug(0.4, 0.70));
  EXPECT_EQ(strict.phase(), Phase::liquid_gas);
}

}  // namespace
}  // namespace granvdw
