// Thresholds files, the energy-scale map, the boundary fit and the
// phase-diagram table.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <random>
#include <sstream>
#include <string>

#include "granvdw/config.hpp"
#include "granvdw/error.hpp"
#include "granvdw/params.hpp"
#include "phase/boundary_fit.hpp"
#include "phase/energy_scale.hpp"
#include "phase/phase_table.hpp"
#include "phase/phase_thresholds.hpp"

namespace granvdw {
namespace {

std::string temp_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("granvdw_phase_" + std::to_string(::getpid()) + "_" + name))
      .string();
}

void write_file(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

std::string read_file(const std::string& path) {
  std::stringstream s;
  s << std::ifstream(path).rdbuf();
  return s.str();
}

TEST(PhaseThresholds, FileAndFlagsOverrideDefaults) {
  const std::string path = temp_path("thresholds.toml");
  write_file(path, "crystal_phi_min = 0.7\naggregate_min = 12\n");
  PhaseThresholds t = load_thresholds(path);
  EXPECT_EQ(t.crystal_phi_min, 0.7);
  EXPECT_EQ(t.aggregate_min, 12);
  EXPECT_EQ(t.gas_phi_min, PhaseThresholds{}.gas_phi_min);
  apply_thresholds(t, {"gas_phi_min=0.002", "x_amplitude_min=1e-1"});
  EXPECT_EQ(t.gas_phi_min, 0.002);
  EXPECT_EQ(t.x_amplitude_min, 0.1);
  // The record of all of them reads back as the same thresholds.
  write_file(path, to_toml(t));
  const PhaseThresholds back = load_thresholds(path);
  EXPECT_EQ(to_toml(back), to_toml(t));
  const auto values = threshold_values(t);
  ASSERT_EQ(values.size(), 30u);
  EXPECT_EQ(values[0].first, "phi_dense");
  const auto gas = std::find_if(values.begin(), values.end(), [](const auto& v) { return v.first == "gas_phi_min"; });
  ASSERT_NE(gas, values.end());
  EXPECT_EQ(gas->second, 0.002);
  std::filesystem::remove(path);
}

TEST(PhaseThresholds, BadInputIsAnError) {
  const std::string path = temp_path("bad.toml");
  write_file(path, "gas_phi_mni = 0.1\n");
  EXPECT_THROW(load_thresholds(path), Error);
  write_file(path, "gas_phi_min = -0.1\n");
  EXPECT_THROW(load_thresholds(path), Error);
  write_file(path, "gas_phi_min = \"low\"\n");
  EXPECT_THROW(load_thresholds(path), Error);
  write_file(path, "aggregate_min = 2.5\n");
  EXPECT_THROW(load_thresholds(path), Error);
  std::filesystem::remove(path);
  PhaseThresholds t;
  EXPECT_THROW(apply_thresholds(t, {"gas_phi_min"}), Error);
  EXPECT_THROW(apply_thresholds(t, {"gas_phi_min=0.1x"}), Error);
  EXPECT_THROW(apply_thresholds(t, {"no_such=1"}), Error);
}

TEST(EnergyScale, MatchesThesisEquation36) {
  // r_e = C0 A^2 R^3 / phi, C0 = 4e-10 pi rho omega^2 / (3 L (1 - eps^2) H)
  // (thesis eq. 3.6-3.7, with its U_vdw = 1e10 H R / 6; our U0 is smaller by
  // H/6, a relative 3e-6).
  Config c;
  c.vdw.h0 = 1e-10;  // the thesis's h_cut in eq. 3.5
  const Params p = derive(c);
  const double rho = c.particles.density, R = p.particles.d / 2, eps = p.contact.eps_pair;
  const double w = p.drive.omega;
  const double c0 = 4e-10 * std::numbers::pi * rho * w * w / (3 * p.slab.L * (1 - eps * eps) * c.vdw.hamaker);
  EnergyScaleMap map;
  map.compute(p, {0.1, 0.46, 0.8}, {0.02, 0.16, 0.3});
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = 0; j < 3; ++j) {
      const double a = map.amplitudes()[i] * p.particles.d, phi = map.fillings()[j];
      EXPECT_NEAR(map.ln_ratio(i, j), std::log(c0 * a * a * R * R * R / phi), 1e-5);
    }
  // The thesis point of fig. 4.2 (A = 0.46 d, phi = 0.16 for the PC-G
  // plug at phi = 0.10 lies nearby): T_g ~ 5 U_vdw.
  EXPECT_NEAR(map.ln_ratio(1, 1), 1.65, 0.01);
}

TEST(EnergyScale, NeedsAVanDerWaalsWell) {
  Config c;
  c.vdw.model = VdwModel::off;
  EnergyScaleMap map;
  EXPECT_THROW(map.compute(derive(c), {0.4}, {0.1}), Error);
}

std::vector<BoundaryPoint> boundary(double c1, double c2, double noise, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> g(0, noise);
  std::vector<BoundaryPoint> pts;
  for (double eps : {0.6, 0.7, 0.8, 0.85, 0.9, 0.95})
    pts.push_back({eps, std::pow((1 - eps * eps) / c1, 1 / c2) + g(rng), noise > 0 ? noise : 0.01});
  return pts;
}

TEST(BoundaryFit, RecoversExactParameters) {
  BoundaryFit fit;
  fit.compute(boundary(1.6, 1.4, 0, 1));
  EXPECT_NEAR(fit.c1(), 1.6, 1e-8);
  EXPECT_NEAR(fit.c2(), 1.4, 1e-8);
  EXPECT_NEAR(fit.chi2(), 0, 1e-12);
  EXPECT_EQ(fit.dof(), 4u);
  EXPECT_NEAR(fit.amplitude_at(0.9), std::pow(0.19 / 1.6, 1 / 1.4), 1e-9);
}

TEST(BoundaryFit, ErrorsCoverTheTruth) {
  // Over repeated noisy boundaries the true c2 lies within one quoted error
  // in about 68% of fits (fewer with 4 degrees of freedom: Student t, 63%).
  int inside1 = 0, inside2 = 0;
  const int n = 400;
  for (int k = 0; k < n; ++k) {
    BoundaryFit fit;
    fit.compute(boundary(1.6, 1.4, 0.01, 100 + static_cast<std::uint64_t>(k)));
    inside1 += std::fabs(fit.c1() - 1.6) < fit.c1_error();
    inside2 += std::fabs(fit.c2() - 1.4) < fit.c2_error();
  }
  EXPECT_NEAR(inside1 / static_cast<double>(n), 0.63, 0.07);
  EXPECT_NEAR(inside2 / static_cast<double>(n), 0.63, 0.07);
}

TEST(BoundaryFit, NeedsThreePoints) {
  BoundaryFit fit;
  auto pts = boundary(1.6, 1.4, 0, 1);
  pts.resize(2);
  EXPECT_THROW(fit.compute(pts), Error);
  pts = boundary(1.6, 1.4, 0, 1);
  pts[0].restitution = 1.0;
  EXPECT_THROW(fit.compute(pts), Error);
}

// A sweep's rows: per point A/d, label by protocol.
const char* kRows =
    "A_d,phi,eps,hamaker,g,seed,protocol,label,warnings\n"
    "0.35,0.16,0.9,8e-20,0,1,random,RCP-G,\n"
    "0.4,0.16,0.9,8e-20,0,1,random,RCP-G,\"not steady: potential energy still drifting, by 3%\"\n"
    "0.4,0.16,0.9,8e-20,0,1,anneal,PC-G,\n"
    "0.45,0.16,0.9,8e-20,0,1,random,PC-G,\n"
    "0.45,0.16,0.9,8e-20,0,1,anneal,PC-G,\n"
    "0.5,0.16,0.9,8e-20,0,1,random,PC-G,\n"
    "0.3,0.16,0.9,8e-20,0,1,random,failed,\n"
    "0.3,0.16,0.9,8e-20,0,1,anneal,cluster,\n"
    "0.5,0.16,0.8,8e-20,0,1,random,RCP-G,\n"
    "0.6,0.16,0.8,8e-20,0,1,random,PC-G,\n";

TEST(PhaseTable, MarksMetastablePointsAndFindsTheBoundary) {
  const std::string in = temp_path("rows.csv");
  write_file(in, kRows);
  PhaseTable t;
  t.read_csv(in);
  t.finish();
  ASSERT_EQ(t.size(), 10u);
  // Sorted by eps first: the eps = 0.8 rows lead.
  EXPECT_EQ(t.get(0, "eps"), "0.8");
  std::map<std::string, std::string> meta;
  for (std::size_t i = 0; i < t.size(); ++i)
    if (t.get(i, "eps") == "0.9") meta[t.get(i, "A_d") + " " + t.get(i, "protocol")] = t.get(i, "metastable");
  EXPECT_EQ(meta["0.4 random"], "yes");  // RCP-G against PC-G
  EXPECT_EQ(meta["0.4 anneal"], "yes");
  EXPECT_EQ(meta["0.45 random"], "no");  // both PC-G
  EXPECT_EQ(meta["0.5 random"], "");     // one protocol only
  EXPECT_EQ(meta["0.3 anneal"], "");     // the failed run does not count
  const auto b = t.rcp_pc_boundary();
  ASSERT_EQ(b.size(), 2u);
  // eps 0.8: between 0.5 and 0.6. eps 0.9: 0.4 is metastable, so between 0.35 and 0.45.
  EXPECT_DOUBLE_EQ(b[0].point.restitution, 0.8);
  EXPECT_DOUBLE_EQ(b[0].point.amplitude, 0.55);
  EXPECT_DOUBLE_EQ(b[0].point.sigma, 0.05);
  EXPECT_DOUBLE_EQ(b[1].point.amplitude, 0.4);
  EXPECT_DOUBLE_EQ(b[1].point.sigma, 0.05);
  EXPECT_DOUBLE_EQ(b[1].phi, 0.16);

  // CSV round trip, the quoted comma included.
  const std::string out = temp_path("table.csv");
  t.write_csv(out);
  PhaseTable back;
  back.read_csv(out);
  ASSERT_EQ(back.size(), t.size());
  for (std::size_t i = 0; i < t.size(); ++i) EXPECT_EQ(back.row(i), t.row(i));
  const std::string md = temp_path("table.md");
  t.write_markdown(md, "fit: none");
  const std::string text = read_file(md);
  EXPECT_NE(text.find("| A/d | phi |"), std::string::npos);
  EXPECT_NE(text.find("| 0.4 | 0.16 | 0.9 | 8e-20 | 0 |  |  | 1 | anneal | PC-G |"),
            std::string::npos);  // h0, damping unknown
  EXPECT_NE(text.find("fit: none"), std::string::npos);
  for (const auto& p : {in, out, md}) std::filesystem::remove(p);
}

// The swap test (thesis 5.3.1) beside random and anneal runs: PC-G at
// A = 0.5 lowered to 0.35 stays PC-G, RCP-G at 0.35 raised to 0.5
// crystallises; a random start from a crystal ("crystal") is no anneal.
const char* kSwapRows =
    "A_d,phi,eps,H,g,seed,protocol,start_A_d,label\n"
    "0.35,0.16,0.9,8e-20,0,1,random,,RCP-G\n"
    "0.35,0.16,0.9,8e-20,0,1,swap,0.5,PC-G\n"
    "0.35,0.16,0.9,8e-20,0,1,crystal,,PC-G\n"
    "0.5,0.16,0.9,8e-20,0,1,random,,PC-G\n"
    "0.5,0.16,0.9,8e-20,0,1,swap,0.35,PC-G\n"
    "0.5,0.16,0.9,8e-20,0,1,anneal,0.6,PC-G\n";

TEST(PhaseTable, SwapIsItsOwnEvidenceNotMetastability) {
  const std::string in = temp_path("swap.csv");
  write_file(in, kSwapRows);
  PhaseTable t;
  t.read_csv(in);
  t.finish();
  std::map<std::string, std::pair<std::string, std::string>> r;  // metastable, swap_test
  for (std::size_t i = 0; i < t.size(); ++i)
    r[t.get(i, "A_d") + " " + t.get(i, "protocol")] = {t.get(i, "metastable"), t.get(i, "swap_test")};
  EXPECT_EQ(r["0.35 random"], std::make_pair(std::string(), std::string()));             // no anneal run to compare
  EXPECT_EQ(r["0.35 swap"], std::make_pair(std::string(), std::string("keeps-start")));  // irreversible
  EXPECT_EQ(r["0.35 crystal"].first, "");
  EXPECT_EQ(r["0.5 swap"].second, "follows-A");  // the RCP plug crystallised
  EXPECT_EQ(r["0.5 random"].first, "no");        // random and anneal agree
  // The random runs still bracket the boundary: 0.35 RCP-G, 0.5 PC-G.
  const auto b = t.rcp_pc_boundary();
  ASSERT_EQ(b.size(), 1u);
  EXPECT_DOUBLE_EQ(b[0].point.amplitude, 0.425);
  std::filesystem::remove(in);
}

// The Hamaker constant's column is "hamaker" (H is the slab thickness in the
// docs); tables written with the old name "H" still read.
TEST(PhaseTable, HamakerColumnAndItsOldName) {
  const std::string in = temp_path("old.csv"), out = temp_path("new.csv");
  write_file(in, "A_d,phi,eps,H,g,seed,protocol,label\n0.4,0.16,0.9,8e-20,0,1,random,PC-G\n");
  PhaseTable t;
  t.read_csv(in);
  t.finish();
  EXPECT_EQ(t.get(0, "hamaker"), "8e-20");
  t.write_csv(out);
  const std::string header = read_file(out).substr(0, read_file(out).find('\n'));
  EXPECT_NE(header.find(",hamaker,"), std::string::npos) << header;
  EXPECT_EQ((header + ",").find(",H,"), std::string::npos) << header;
  for (const auto& p : {in, out}) std::filesystem::remove(p);
}

TEST(PhaseTable, RejectsUnknownColumnsAndRaggedRows) {
  const std::string in = temp_path("bad.csv");
  PhaseTable t;
  write_file(in, "A_d,colour\n0.4,red\n");
  EXPECT_THROW(t.read_csv(in), Error);
  write_file(in, "A_d,label\n0.4\n");
  EXPECT_THROW(t.read_csv(in), Error);
  std::filesystem::remove(in);
}

}  // namespace
}  // namespace granvdw
