// The thesis's criteria one by one (docs/phases.md): a minority crystal in
// the dense part, the N_b = 0 gas, clusters of two or more, Z to the first
// minimum of g(r), the plug's motion, independent frames, and the decision
// arithmetic on handmade evidence.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "analysis/lattices.hpp"
#include "analysis/phase/packings.hpp"
#include "phase/first_shell.hpp"
#include "phase/frame_spacing.hpp"
#include "phase/phase_classifier.hpp"
#include "phase/phase_evidence.hpp"
#include "phase/plug_motion.hpp"
#include "pipeline.hpp"

namespace granvdw {
namespace {

constexpr double kD = 70e-6;

Evidence evidence_of(const std::vector<Frame>& frames, const PhaseThresholds& t = {}) {
  FrameAnalysis analysis;
  PhaseEvidence evidence(t);
  for (const Frame& f : frames) {
    analysis.compute(f);
    evidence.accumulate(f, analysis);
  }
  return evidence.evidence();
}

Phase label(const Evidence& e, const PhaseThresholds& t = {}) {
  PhaseClassifier c(t);
  c.compute(e);
  return c.phase();
}

// An fcc block of 560 particles (4 x 7 x 5 cells, 5.7 d long) between the
// walls, a jammed random packing of three times as many beside it, and a gas
// at phi ~ 0.03 in the rest of a 44 d box: the crystal is 25% of the dense part.
Frame quarter_crystal(std::uint64_t seed) {
  Frame f = packing::crystal_plug(lattice::fcc({4, 7, 5}, kD), 44 * kD);
  std::mt19937_64 rng(seed);
  packing::jitter(f, 0.004 * kD, rng);
  const std::size_t crystal = f.size();
  packing::add_jammed(f, {6.2 * kD, 25 * kD, f.box.zlo, f.box.zhi}, 3 * crystal, seed);
  const packing::Region gas{26 * kD, 43 * kD, f.box.zlo, f.box.zhi};
  const double volume = (gas.x1 - gas.x0) * f.box.ly * f.box.lz();
  packing::add_gas(f, gas, static_cast<std::size_t>(packing::volume_fraction_count(0.03, volume, kD)), rng);
  return f;
}

TEST(PhaseCriteria, QuarterCrystalWithSharpPeaksIsPcG) {
  const Evidence e = evidence_of({quarter_crystal(1)});
  // A minority of the dense part is crystalline, yet its narrow phi_loc peak
  // is the mode and its q6 peak at 0.575 stands well above its flanks.
  EXPECT_LT(e.crystalline_fraction, 0.5);
  EXPECT_NEAR(e.phi_pmax, 0.74, 0.015);
  EXPECT_GT(e.q6_fcc.weight, 0.25);  // the crystal and the random packing's share of the window
  EXPECT_GT(e.q6_fcc.sharpness, 0.5);
  EXPECT_LT(e.q6_hcp.sharpness, 0.4);  // the broad distribution of the random packing
  EXPECT_EQ(label(e), Phase::pc_gas);
  // The rule before the thesis reading (half the dense part solid-like) said RCP-G.
  PhaseThresholds no_peaks;
  no_peaks.q6_sharp_min = 0.99;
  EXPECT_EQ(label(e, no_peaks), Phase::rcp_gas);
}

// A jammed aggregate with dimers beside it: no particle without a neighbour,
// so no gas peak at q6 = 0, although 5% of the particles sit in aggregates
// of fewer than aggregate_min.
TEST(PhaseCriteria, AggregateWithDimersButNoLoneParticleIsCluster) {
  Frame f;
  f.diameter = kD;
  f.box = {40 * kD, 10 * kD, 0, 7 * kD};
  packing::add_jammed(f, {0, 16 * kD, 0, 7 * kD}, 1450, 7);
  std::mt19937_64 rng(8);
  const std::size_t first = f.size();
  packing::add_gas(f, {18 * kD, 39 * kD, 0, 7 * kD}, 32, rng);
  // Each gas particle gets a partner at 0.995 d along y.
  for (std::size_t i = first; i < first + 32; ++i) {
    f.x.push_back(f.x[i]);
    f.y.push_back(Box::wrap(f.y[i] + 0.995 * kD, f.box.ly));
    f.z.push_back(f.z[i]);
  }
  const Evidence e = evidence_of({f});
  EXPECT_GT(e.gas_fraction, 0.04);
  EXPECT_EQ(e.isolated_fraction, 0);
  EXPECT_EQ(e.gas_phi, 0);
  EXPECT_EQ(label(e), Phase::cluster);
}

TEST(PhaseCriteria, SingletonSolidParticlesAreNoClusters) {
  // A jammed packing has scattered solid-like particles, many of them alone.
  Frame f;
  f.diameter = kD;
  f.box = {16 * kD, 10 * kD, 0, 7 * kD};
  packing::add_jammed(f, {0, 0, 0, 7 * kD}, 1400, 3);
  FrameAnalysis a;
  a.compute(f);
  std::size_t pairs_or_more = 0, singletons = 0;
  for (std::size_t s : a.clusters().sizes()) (s >= 2 ? pairs_or_more : singletons) += 1;
  ASSERT_GT(singletons, 0u);
  PhaseEvidence ev;
  ev.accumulate(f, a);
  const Evidence e = ev.evidence();
  EXPECT_EQ(e.solid_clusters, static_cast<double>(pairs_or_more));
  EXPECT_EQ(e.largest_solid_cluster, pairs_or_more ? static_cast<double>(a.clusters().largest()) : 0.0);
  // Lone solid-like particles only: no cluster at all.
  Frame two = lattice::fcc({3, 3, 3}, kD);
  for (double& x : two.x) x *= 3;  // spread the lattice: everyone alone
  for (double& y : two.y) y *= 3;
  two.box.lx *= 3;
  two.box.ly *= 3;
  PhaseEvidence alone;
  a.compute(two);
  alone.accumulate(two, a);
  EXPECT_EQ(alone.evidence().largest_solid_cluster, 0);
  EXPECT_EQ(alone.evidence().largest_xi12_cluster, 0);
}

std::vector<std::uint8_t> everyone(const Frame& f) { return std::vector<std::uint8_t>(f.size(), 1); }

TEST(PhaseCriteria, ZAtTheFirstMinimumOfGr) {
  // Known packings: the first shell is 6 (simple cubic), 8 (bcc), 12 (fcc)
  // neighbours in the bulk; the wall layers have fewer, exactly as within
  // 1.01 d of the perfect lattice.
  for (const Frame& f :
       {lattice::simple_cubic({6, 6, 5}, kD), lattice::bcc({5, 5, 4}, kD), lattice::fcc({4, 4, 4}, kD)}) {
    FrameAnalysis a;
    a.compute(f);
    double z = 0;
    for (int zi : a.coordination()) z += zi;
    FirstShell shell;
    shell.accumulate(f, everyone(f));
    const FirstShellResult r = shell.result();
    EXPECT_NEAR(r.z_mean, z / static_cast<double>(f.size()), 1e-12);
    EXPECT_GT(r.r_min, 1.02);
    EXPECT_LT(r.r_min, 1.15);
  }
  // Thermal motion of 0.02 d: within 1.01 d only about half the bonds of
  // fcc remain, to the first minimum all of them.
  Frame f = lattice::fcc({4, 4, 4}, kD);
  FrameAnalysis a;
  a.compute(f);
  double perfect = 0;
  for (int zi : a.coordination()) perfect += zi;
  perfect /= static_cast<double>(f.size());
  std::mt19937_64 rng(2);
  packing::jitter(f, 0.02 * kD, rng);
  a.compute(f);
  double within = 0;
  for (int zi : a.coordination()) within += zi;
  within /= static_cast<double>(f.size());
  FirstShell shell;
  shell.accumulate(f, everyone(f));
  const FirstShellResult r = shell.result();
  EXPECT_LT(within, 0.75 * perfect);
  EXPECT_NEAR(r.z_mean, perfect, 0.05);
  EXPECT_NEAR(r.z_dense, r.z_mean, 1e-12);
  EXPECT_GT(r.second_peak, 1);
}

TEST(PhaseCriteria, ThinBoxHasNoFirstShellButIsClassified) {
  // A 2.5 d gap leaves no g(r) range beyond 1.6 d: NaN, not an error.
  Frame f;
  f.diameter = kD;
  f.box = {30 * kD, 10 * kD, 0, 2.5 * kD};
  std::mt19937_64 rng(5);
  packing::add_gas(f, {0, 0, 0, 2.5 * kD}, 100, rng);
  FirstShell shell;
  shell.accumulate(f, everyone(f));
  EXPECT_TRUE(shell.too_small());
  EXPECT_TRUE(std::isnan(shell.result().r_min));
  const Evidence e = evidence_of({f});
  EXPECT_TRUE(std::isnan(e.shell.z_width));
  EXPECT_EQ(e.z_shell_width, 0);
  EXPECT_EQ(label(e), Phase::homogeneous_gas);
}

TEST(PhaseCriteria, SwingsCountReversalsBeyondTheThreshold) {
  EXPECT_EQ(count_swings(std::vector<double>{0, 2, 0, 2, 0}, 1), 3);
  EXPECT_EQ(count_swings(std::vector<double>{0, 1, 2, 3, 4}, 1), 0);        // drift
  EXPECT_EQ(count_swings(std::vector<double>{0, 0.5, 0, 0.5, 0}, 1), 0);    // wobble
  EXPECT_EQ(count_swings(std::vector<double>{0, 3, 2.5, 3.5, 0.5}, 1), 1);  // one return
}

// An fcc plug that moves by `dx(k)` diameters along x in frame k, through
// the periodic boundary, over a gas.
std::vector<Frame> moving_plug(double (*dx)(int), int frames) {
  std::vector<Frame> out;
  for (int k = 0; k < frames; ++k) {
    Frame f = packing::crystal_plug(lattice::fcc({6, 7, 5}, kD), 40 * kD);
    for (double& x : f.x) x = Box::wrap(x + (dx(k) - 4) * kD, f.box.lx);
    std::mt19937_64 rng(static_cast<std::uint64_t>(k) + 1);
    packing::jitter(f, 0.004 * kD, rng);
    const double start = Box::wrap((dx(k) - 4 + 9.5) * kD, f.box.lx);
    for (int i = 0; i < 60; ++i) {  // gas in the 28 d beyond the plug, across the boundary
      const double x = Box::wrap(start + 28 * kD * std::uniform_real_distribution<double>(0, 1)(rng), f.box.lx);
      packing::add_gas(f, {x, x + 0.01 * kD, f.box.zlo, f.box.zhi}, 1, rng);
    }
    out.push_back(f);
  }
  return out;
}

TEST(PhaseCriteria, OscillatingPlugIsDetected) {
  const auto swinging = moving_plug([](int k) { return 3 * std::sin(k * 3.14159265358979 / 2); }, 8);
  const Evidence e = evidence_of(swinging);
  EXPECT_NEAR(e.plug.x.amplitude, 3, 0.1);
  EXPECT_GE(e.plug.x.swings, 3);
  EXPECT_TRUE(e.plug.x.oscillates);
  EXPECT_FALSE(e.plug.z.oscillates);
  EXPECT_GT(e.plug.concentration, 0.8);
  PhaseClassifier c;
  c.compute(e);
  EXPECT_EQ(c.phase(), Phase::pc_gas);
  ASSERT_FALSE(c.remarks().empty());
  EXPECT_NE(c.remarks().back().find("oscillates along x"), std::string::npos);
  // Drifting across the periodic boundary (unwrapped) is no oscillation.
  const auto drifting = moving_plug([](int k) { return 9.0 * k; }, 5);
  const Evidence d = evidence_of(drifting);
  EXPECT_NEAR(d.plug.x.amplitude, 18, 0.1);
  EXPECT_FALSE(d.plug.x.oscillates);
}

TEST(PhaseCriteria, IndependentFramesAreSpacedFromTheEnd) {
  const std::vector<std::int64_t> steps = {0, 5000, 10000, 15000, 20000, 25000, 30000};
  EXPECT_EQ(spaced_frames(steps, 0, 10000, 20), (std::vector<std::size_t>{0, 2, 4, 6}));
  EXPECT_EQ(spaced_frames(steps, 0, 12000, 20), (std::vector<std::size_t>{0, 3, 6}));  // 30000, 15000, 0
  EXPECT_EQ(spaced_frames(steps, 3, 10000, 20), (std::vector<std::size_t>{4, 6}));     // steady from frame 3
  EXPECT_EQ(spaced_frames(steps, 0, 0, 3), (std::vector<std::size_t>{4, 5, 6}));
  EXPECT_EQ(spaced_frames(steps, 0, 5000, 2), (std::vector<std::size_t>{5, 6}));
  EXPECT_TRUE(spaced_frames(steps, 7, 0, 3).empty());
}

// The decision arithmetic on handmade evidence (phase_classifier.hpp).
Evidence plug(double q6_sharpness, double phi_pmax) {
  Evidence e;
  e.frames = 1;
  e.particles = 10000;
  e.gas_phi = 0.02;
  e.free_fraction = 0.2;
  e.largest_aggregate = 0.75;
  e.dense_fraction = 0.8;
  e.z_dense = 7;
  e.phi_pmax = phi_pmax;
  e.q6_sharpness = q6_sharpness;
  e.z12_fraction = 0.3;
  e.x_amplitude = 0.6;
  e.x_noise = 0.01;
  return e;
}

TEST(PhaseDecisions, MarginIsTheSmallestRelativeDistance) {
  PhaseClassifier c;
  c.compute(plug(0.3, 0.64));
  EXPECT_EQ(c.phase(), Phase::rcp_gas);
  // contacts? (7 - 3.5)/3.5 = 1; extent? either max((0.8 - 0.1)/0.1, (0.75 - 0.5)/0.5) = 7; so cohesive? 1;
  // gas? min((0.02 - 1e-3)/1e-3, (0.2 - 0.02)/0.02) = 9;
  // crystal? min((0.3 - 0.5)/0.5, (0.64 - 0.69)/0.69, (0.3 - 0.05)/0.05) = -0.4.
  ASSERT_EQ(c.decisions().size(), 5u);
  EXPECT_TRUE(c.decisions()[0].part);
  EXPECT_DOUBLE_EQ(c.decisions()[0].robustness, 1);
  EXPECT_DOUBLE_EQ(c.decisions()[1].robustness, 7);
  EXPECT_DOUBLE_EQ(c.decisions()[2].robustness, 1);
  EXPECT_FALSE(c.decisions()[2].part);
  EXPECT_DOUBLE_EQ(c.decisions()[3].robustness, 9);
  EXPECT_DOUBLE_EQ(c.decisions()[4].robustness, -0.4);
  EXPECT_DOUBLE_EQ(c.margin(), 0.4);
  EXPECT_EQ(c.nearest().quantity, "q6_sharpness");
  EXPECT_EQ(c.nearest().threshold_name, "q6_sharp_min");
  EXPECT_TRUE(c.remarks().empty());

  c.compute(plug(0.8, 0.74));
  EXPECT_EQ(c.phase(), Phase::pc_gas);
  EXPECT_DOUBLE_EQ(c.margin(), (0.74 - 0.69) / 0.69);
}

TEST(PhaseDecisions, ThesisOrderOfTheQuestions) {
  // No gas beside a packing: a cluster, however crystalline.
  Evidence e = plug(0.9, 0.74);
  e.gas_phi = 0;
  e.free_fraction = 0;
  PhaseClassifier c;
  c.compute(e);
  EXPECT_EQ(c.phase(), Phase::cluster);
  // No contact network (Z far below a packing's) and no dominant aggregate:
  // not cohesive, whatever the gas.
  e = plug(0.9, 0.74);
  e.z_dense = 1;
  e.largest_aggregate = 0.05;
  c.compute(e);
  EXPECT_EQ(c.phase(), Phase::liquid_gas);  // still modulated along x
  e.x_amplitude = 0.01;
  c.compute(e);
  EXPECT_EQ(c.phase(), Phase::homogeneous_gas);
  e.shell.second_peak = 0.3;  // a second g(r) peak: liquid (thesis 4.2.2)
  c.compute(e);
  EXPECT_EQ(c.phase(), Phase::homogeneous_liquid);
  e.shell.second_peak = 0;
  e.z_shell_width = 2.5;  // or a wide Z distribution to a first-shell minimum
  c.compute(e);
  EXPECT_EQ(c.phase(), Phase::homogeneous_liquid);
  e.dense_fraction = 0.2;  // but most particles at gas density: no liquid fills the box
  c.compute(e);
  EXPECT_EQ(c.phase(), Phase::homogeneous_gas);
}

TEST(PhaseDecisions, NucleiInAnRcpPlugAreRemarked) {
  PhaseClassifier c;
  c.compute(plug(0.8, 0.65));
  EXPECT_EQ(c.phase(), Phase::rcp_gas);
  ASSERT_EQ(c.remarks().size(), 1u);
  EXPECT_NE(c.remarks()[0].find("crystal nuclei"), std::string::npos);
}

TEST(PhaseDecisions, ThresholdsMoveTheLabel) {
  PhaseThresholds t;
  t.crystal_phi_min = 0.66;
  PhaseClassifier c(t);
  c.compute(plug(0.8, 0.68));
  EXPECT_EQ(c.phase(), Phase::pc_gas);
  t.contact_z_min = 8;
  PhaseClassifier strict(t);
  strict.compute(plug(0.8, 0.68));
  EXPECT_EQ(strict.phase(), Phase::liquid_gas);
}

// The consistency rules of phase_classifier.hpp, over a grid of evidence
// that spans every branch: whatever the numbers, a label never contradicts
// the evidence it rests on.
TEST(PhaseConsistency, NoLabelContradictsItsEvidence) {
  const PhaseThresholds t;
  PhaseClassifier c(t);
  std::size_t cases = 0;
  std::vector<std::size_t> seen(8, 0);
  for (double free : {0.0, 0.005, 0.05, 0.4})
    for (double largest : {0.01, 0.3, 0.6, 0.995, 1.0})
      for (double z : {0.5, 2.0, 4.7, 6.5, 11.0})
        for (double phi : {double(NAN), 0.52, 0.59, 0.64, 0.745})
          for (double dense : {0.0, 0.05, 0.3, 0.9})
            for (double x : {0.005, 0.03, 0.1, 0.5})
              for (double second : {0.0, 0.4}) {
                Evidence e;
                e.frames = 3;
                e.particles = 5000;
                e.free_fraction = free;
                e.gas_phi = free * 0.3;
                e.largest_aggregate = largest;
                e.z_dense = z;
                e.phi_pmax = phi;
                e.dense_fraction = dense;
                e.x_amplitude = x;
                e.x_noise = 0.0125;
                e.shell.second_peak = second;
                e.q6_sharpness = phi > 0.7 ? 0.8 : 0.2;
                e.z12_fraction = phi > 0.7 ? 0.2 : 0.01;
                c.compute(e);
                ++cases;
                const Phase p = c.phase();
                ++seen[static_cast<std::size_t>(p)];
                const bool gas = e.gas_phi >= t.gas_phi_min && free >= t.free_fraction_min;
                const std::string where = std::string(to_string(p)) + " for free " + std::to_string(free) +
                                          " largest " + std::to_string(largest) + " Z " + std::to_string(z) +
                                          " phi_pmax " + std::to_string(phi) + " dense " + std::to_string(dense) +
                                          " x " + std::to_string(x);
                // No coexistence without a gas beside the dense part.
                if (p == Phase::rcp_gas || p == Phase::pc_gas || p == Phase::liquid_gas) {
                  EXPECT_TRUE(gas) << where;
                }
                // Nothing homogeneous that one aggregate holds together, or that is modulated along x.
                if (p == Phase::homogeneous_gas || p == Phase::homogeneous_liquid) {
                  EXPECT_LT(largest, t.aggregate_share_min) << where;
                  EXPECT_LT(x, std::max(t.x_amplitude_min, t.noise_factor * e.x_noise)) << where;
                }
                // One contact network of nearly everything and no gas: a cluster, whatever its packing.
                if (largest >= 0.9 && z >= t.contact_z_min && !gas) {
                  EXPECT_EQ(p, Phase::cluster) << where;
                }
                if (p == Phase::cluster) {
                  EXPECT_FALSE(gas) << where;
                }
                // A liquid fills the box: most particles at liquid density.
                if (p == Phase::homogeneous_liquid) {
                  EXPECT_GE(dense, t.liquid_dense_min) << where;
                }
                // A coexistence of the cohesive kind has a plug held by contacts.
                if (p == Phase::rcp_gas || p == Phase::pc_gas) {
                  EXPECT_GE(z, t.contact_z_min) << where;
                }
              }
  EXPECT_EQ(cases, 4u * 5 * 5 * 5 * 4 * 4 * 2);
  // The grid reaches every label but the wave (no z-profile evidence here).
  for (Phase p : {Phase::cluster, Phase::rcp_gas, Phase::pc_gas, Phase::liquid_gas, Phase::homogeneous_gas,
                  Phase::homogeneous_liquid, Phase::undecided})
    EXPECT_GT(seen[static_cast<std::size_t>(p)], 0u) << to_string(p);
}

// The three states of the issue that the old packing gate mislabelled.
TEST(PhaseConsistency, BoxSpanningAggregatesWithoutGasAreClusters) {
  PhaseClassifier c;
  Evidence e;
  e.frames = 3;
  e.particles = 4500;
  // A porous aggregate of every particle (Z 4.7, phi_pmax 0.58): once L-G.
  e.largest_aggregate = 1.0;
  e.z_dense = 4.7;
  e.phi_pmax = 0.58;
  e.dense_fraction = 0.6;
  e.x_amplitude = 0.4;
  e.x_noise = 0.013;
  c.compute(e);
  EXPECT_EQ(c.phase(), Phase::cluster);
  // Gas 0.5 %, largest aggregate 0.995, x amplitude 0.19: once homogeneous-liquid.
  e.free_fraction = 0.005;
  e.gas_phi = 0.002;
  e.largest_aggregate = 0.995;
  e.x_amplitude = 0.19;
  e.shell.second_peak = 0.5;
  c.compute(e);
  EXPECT_EQ(c.phase(), Phase::cluster);
  // Another code's cluster at phi_pmax 0.5755, Z 6.85: once homogeneous-liquid.
  e.z_dense = 6.85;
  e.phi_pmax = 0.5755;
  c.compute(e);
  EXPECT_EQ(c.phase(), Phase::cluster);
  ASSERT_FALSE(c.remarks().empty());
  EXPECT_NE(c.remarks()[0].find("loose"), std::string::npos);
}

TEST(PhaseConsistency, PlugsWhoseSurfaceFacesTheGasAreCoexistence) {
  PhaseClassifier c;
  // A young plug beside 45 % gas: phi_pmax 0.641, mean Z 5.16 (once L-G).
  Evidence e = plug(0.2, 0.641);
  e.z_dense = 5.16;
  e.free_fraction = 0.45;
  e.largest_aggregate = 0.5;
  e.dense_fraction = 0.5;
  c.compute(e);
  EXPECT_EQ(c.phase(), Phase::rcp_gas);
  // The crystallising plug: phi_pmax 0.745, Z 5.78, 12 % crystalline (once L-G).
  e = plug(0.7, 0.745);
  e.z_dense = 5.78;
  e.free_fraction = 0.45;
  e.largest_aggregate = 0.48;
  e.z12_fraction = 0.08;
  c.compute(e);
  EXPECT_EQ(c.phase(), Phase::pc_gas);
}

}  // namespace
}  // namespace granvdw
