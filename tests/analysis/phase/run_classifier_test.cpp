// RunClassifier and granvdw-analyze classify on real files: a short run of
// the simulator started from a crystal plug beside a gas, and a trajectory
// of "another program" without parameters or energies.
#include "phase/run_classifier.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

#include "analysis/lattices.hpp"
#include "analysis/phase/packings.hpp"
#include "granvdw/error.hpp"
#include "granvdw/h5md_writer.hpp"

namespace granvdw {
namespace {

constexpr double kD = 70e-6;

std::string temp_path(const std::string& name) {
  // Per process: CTest runs each test of this file as its own process, in parallel.
  return (std::filesystem::temp_directory_path() /
          ("granvdw_run_classifier_" + std::to_string(::getpid()) + "_" + name))
      .string();
}

// One frame as an H5MD file of "another program": no configuration, no
// energy series. The crystal rests, the gas moves at 0.01 m/s.
void write_start(const std::string& path, const Frame& f) {
  H5mdLayout layout;
  layout.n = f.size();
  layout.lx = f.box.lx;
  layout.ly = f.box.ly;
  layout.lz = f.box.lz();
  layout.double_precision = true;
  H5mdWriter w = H5mdWriter::create(path, layout, true);
  std::vector<double> z(f.z), v(f.size(), 0.0), vz(f.size(), 0.0);
  for (double& zi : z) zi -= f.box.zlo;
  std::mt19937_64 rng(7);
  std::normal_distribution<double> g(0, 0.01);
  for (std::size_t i = 1400; i < f.size(); ++i) vz[i] = g(rng);
  w.write_frame(0, 0.0, f.x.data(), f.y.data(), z.data(), v.data(), v.data(), vz.data(), 0, f.box.lz());
  w.flush();
}

// 1400 fcc particles (10 x 7 x 5 cells) between the walls, 0.1 d of room
// above and below, 3% gas beside them in a 40 d box.
Frame plug_and_gas() {
  Frame f = packing::crystal_plug(lattice::fcc({10, 7, 5}, kD), 40 * kD);
  f.box.zlo -= 0.1 * kD;
  f.box.zhi += 0.1 * kD;
  const double xmax = *std::max_element(f.x.begin(), f.x.end());
  std::mt19937_64 rng(3);
  const packing::Region gas{xmax + kD, f.box.lx - kD, f.box.zlo, f.box.zhi};
  packing::add_gas(f, gas, 100, rng);
  return f;
}

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

class RealRun : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    const Frame f = plug_and_gas();
    start_ = temp_path("start.h5");
    run_ = temp_path("run.h5");
    write_start(start_, f);
    // 4000 steps of the thesis model under a weak drive (A = 0.1 d), a frame
    // every 500 steps, energies every 20.
    const std::string cmd = std::string(GRANVDW_BINARY_DIR) + "/sim/granvdw-sim " + GRANVDW_SOURCE_DIR +
                            "/data/thesis.toml -o " + run_ + " --force -q --threads 1" +
                            " --set init.mode=file --set init.from=" + start_ +
                            " --set box.lx=" + number(f.box.lx / kD) + " --set box.ly=" + number(f.box.ly / kD) +
                            " --set box.lz=" + number(f.box.lz() / kD) +
                            " --set system.n_particles=" + std::to_string(f.size()) +
                            " --set drive.amplitude=0.1 --set run.steps=4000 --set output.snapshot_every=500" +
                            " --set output.thermo_every=20 --set output.checkpoint_every=0";
    ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  }
  static void TearDownTestSuite() {
    for (const auto& p : {start_, run_, run_ + ".ckpt"}) std::filesystem::remove(p);
  }
  static std::string start_, run_;
};
std::string RealRun::start_, RealRun::run_;

TEST_F(RealRun, CrystalPlugStaysPcG) {
  ClassifyOptions o;
  o.last = 4;
  RunClassifier run(o);
  run.compute(run_);
  EXPECT_EQ(run.classifier().phase(), Phase::pc_gas);
  // phi_pmax 0.745 against crystal_phi_min 0.69 (phase_classifier_test).
  EXPECT_GT(run.classifier().margin(), 0.05);
  const Evidence e = run.evidence().evidence();
  EXPECT_GT(e.fcc_fraction, 0.8);
  EXPECT_NEAR(e.phi_pmax, 0.74, 0.02);
  // The run's own parameters, from its /parameters/config.
  EXPECT_DOUBLE_EQ(run.parameters().amplitude_d, 0.1);
  EXPECT_DOUBLE_EQ(run.parameters().restitution, 0.9);
  EXPECT_EQ(run.parameters().init_mode, "file");
  EXPECT_EQ(run.parameters().particles, 1500);
  // No two frames of 4000 steps are 1e6 steps apart: the last 4 of the 9
  // frames (steps 0 ... 4000) instead, with a warning.
  EXPECT_EQ(run.frame_steps(), (std::vector<std::int64_t>{2500, 3000, 3500, 4000}));
  EXPECT_TRUE(run.steadiness().checked);
  const auto& w = run.warnings();
  EXPECT_TRUE(std::any_of(w.begin(), w.end(), [](const std::string& s) {
    return s.find("which are not independent") != std::string::npos;
  }));
}

TEST_F(RealRun, FramesAreSpacedWhenTheyCanBe) {
  ClassifyOptions o;
  o.last = 4;
  o.spacing = 1000;
  o.from_step = 0;
  RunClassifier run(o);
  run.compute(run_);
  EXPECT_EQ(run.frame_steps(), (std::vector<std::int64_t>{1000, 2000, 3000, 4000}));
  o.spacing = 1500;  // 4000, 2500, 1000: three frames, enough
  RunClassifier sparse(o);
  sparse.compute(run_);
  EXPECT_EQ(sparse.frame_steps(), (std::vector<std::int64_t>{1000, 2500, 4000}));
}

// The spacing is a time: in a run at twice the step, 1.5 ms are 750 steps
// (the frames' times tell it), where 1500 steps would pool only two frames.
TEST_F(RealRun, DefaultSpacingIsATimeInTheRunsOwnSteps) {
  const std::string coarse = temp_path("coarse.h5");
  const std::string cmd =
      std::string(GRANVDW_BINARY_DIR) + "/sim/granvdw-sim " + GRANVDW_SOURCE_DIR + "/data/thesis.toml -o " + coarse +
      " --force -q --threads 1 --set init.mode=file" + " --set init.from=" + run_ +
      " --set init.frame=0 --set run.dt=2e-6 --set run.steps=2000" +
      " --set output.snapshot_every=250 --set output.checkpoint_every=0" +
      " --set drive.amplitude=0.1 --set system.n_particles=" + std::to_string(plug_and_gas().size()) +
      " --set box.lx=" + number(plug_and_gas().box.lx / kD) + " --set box.ly=" + number(plug_and_gas().box.ly / kD) +
      " --set box.lz=" + number(plug_and_gas().box.lz() / kD);
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  ClassifyOptions o;
  o.last = 4;
  o.spacing_time = 1.5e-3;
  o.from_step = 0;
  RunClassifier run(o);
  run.compute(coarse);
  EXPECT_EQ(run.spacing(), 750);
  EXPECT_EQ(run.frame_steps(), (std::vector<std::int64_t>{500, 1250, 2000}));
  std::filesystem::remove(coarse);
}

TEST_F(RealRun, CommandLineReportsLabelAndEvidence) {
  const std::string json = temp_path("classify.json"), row = temp_path("row.csv");
  const std::string cmd = std::string(GRANVDW_BINARY_DIR) + "/analysis/cli/granvdw-analyze classify " + run_ +
                          " --last 4 --json --protocol swap --start-amplitude 0.5 -o " + json + " --csv " + row +
                          " 2>/dev/null";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  std::stringstream s;
  s << std::ifstream(json).rdbuf();
  EXPECT_NE(s.str().find("\"label\": \"PC-G\""), std::string::npos) << s.str();
  EXPECT_NE(s.str().find("\"protocol\": \"swap\""), std::string::npos);
  for (const char* field : {"\"crystalline_fraction\": ", "\"phi_pmax_all\": ", "\"q6_fcc\": {", "\"sharp\": true",
                            "\"z_gmin_mean\": ", "\"gr_second_peak\": ", "\"isolated_fraction\": ",
                            "\"largest_xi12_cluster\": ", "\"plug\": {", "\"oscillates\": false",
                            "\"start_A_d\": 0.5"})
    EXPECT_NE(s.str().find(field), std::string::npos) << field;
  std::stringstream r;
  r << std::ifstream(row).rdbuf();
  EXPECT_EQ(r.str().substr(0, 10), "path,A_d,p");
  EXPECT_NE(r.str().find(",swap,0.5,1500,PC-G,"), std::string::npos) << r.str();
  for (const auto& p : {json, row}) std::filesystem::remove(p);
}

TEST_F(RealRun, ForeignFileIsClassifiedWithWarnings) {
  // The start file has one frame and no energies or parameters.
  ClassifyOptions o;
  EXPECT_THROW(RunClassifier(o).compute(start_), Error);  // no diameter known
  o.diameter = kD;
  RunClassifier run(o);
  run.compute(start_);
  EXPECT_EQ(run.classifier().phase(), Phase::pc_gas);
  EXPECT_FALSE(run.steadiness().checked);
  const auto& w = run.warnings();
  const auto has = [&](const char* text) {
    return std::any_of(w.begin(), w.end(), [&](const std::string& s) { return s.find(text) != std::string::npos; });
  };
  EXPECT_TRUE(has("no /parameters/config"));
  EXPECT_TRUE(has("no energy series: steady state not checked"));
  EXPECT_TRUE(std::isnan(run.parameters().amplitude_d));
}

}  // namespace
}  // namespace granvdw
