// Configuration: parsing, overrides, validation messages, exact round trip.
#include <gtest/gtest.h>

#include "granvdw/config.hpp"
#include "granvdw/error.hpp"
#include "granvdw/params.hpp"

namespace granvdw {
namespace {

std::string error_of(const std::string& text, const std::vector<std::string>& overrides = {}) {
  try {
    parse_config(text, "test.toml", overrides);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(Config, ThesisFileGivesThesisSystem) {
  const Config c = load_config(GRANVDW_SOURCE_DIR "/data/thesis.toml");
  const Params p = derive(c);
  EXPECT_EQ(p.n, 18090);
  EXPECT_NEAR(p.m, 1.598e-9, 0.001e-9);
  EXPECT_NEAR(p.mu_pair, 1.340e-6, 0.001e-6);
  EXPECT_NEAR(p.t_contact, 1.257e-4, 0.001e-4);
  EXPECT_NEAR(p.eps_wall, 0.928, 0.0005);
  EXPECT_NEAR(p.U0, 4.67e-15, 0.005e-15);
  EXPECT_EQ(c.vdw.model, VdwModel::shifted);
}

TEST(Config, WallRestitutionSetsItsOwnDashpot) {
  const Config c = parse_config("[contact]\nwall_restitution = 0.9\n", "t");
  EXPECT_NEAR(derive(c).mu_wall, 1.895e-6, 0.001e-6);
  EXPECT_NEAR(derive(c).eps_wall, 0.9, 1e-12);
}

TEST(Config, OverridesApplyAfterTheFileAndAcceptBareWords) {
  const Config c = parse_config("[drive]\namplitude = 0.3\n", "t",
                                {"drive.amplitude=0.5", "vdw.model=off", "system.n_particles=100"});
  EXPECT_EQ(c.drive.amplitude, 0.5);
  EXPECT_EQ(c.vdw.model, VdwModel::off);
  EXPECT_EQ(derive(c).n, 100);
  EXPECT_FALSE(c.system.filling_fraction.has_value());
}

TEST(Config, RoundTripIsExact) {
  Config c = parse_config("[drive]\namplitude = 0.123456789012345678\n[contact]\nrestitution = 0.7\n", "t");
  c.run.dt = 1.0 / 3.0 * 1e-6;
  const Config back = parse_config(to_toml(c), "round trip");
  EXPECT_EQ(back.drive.amplitude, c.drive.amplitude);
  EXPECT_EQ(back.run.dt, c.run.dt);
  EXPECT_TRUE(differing_keys(c, back).empty());
  Config other = c;
  other.drive.frequency = 60;
  EXPECT_EQ(differing_keys(c, other), std::vector<std::string>{"drive.frequency"});
}

TEST(Config, ErrorsNameTheKeyAndTheReason) {
  EXPECT_NE(error_of("[contact]\nstiffnes = 1\n").find("contact.stiffnes: unknown key"), std::string::npos);
  EXPECT_NE(error_of("[contact]\nstiffness = -1\n").find("contact.stiffness"), std::string::npos);
  EXPECT_NE(error_of("[contact]\nrestitution = 1.2\n").find("contact.restitution"), std::string::npos);
  EXPECT_NE(error_of("[contact]\nrestitution = \"high\"\n").find("expected a number"), std::string::npos);
  EXPECT_NE(error_of("[vdw]\nmodel = \"lj\"\n").find("vdw.model"), std::string::npos);
  EXPECT_NE(error_of("[system]\nfilling_fraction = 0.8\n").find("cannot be packed"), std::string::npos);
  EXPECT_NE(error_of("[run]\ndt = 2e-5\n").find("run.dt"), std::string::npos);
  EXPECT_NE(error_of("[run]\nsteps = 1.5\n").find("run.steps: expected an integer"), std::string::npos);
  EXPECT_NE(error_of("", {"drive.amp=1"}).find("--set drive.amp=1: drive.amp: unknown key"), std::string::npos);
  EXPECT_NE(error_of("[run\n").find("test.toml: line 1"), std::string::npos);
  EXPECT_EQ(error_of("[run]\nsteps = 1e3\n"), "");  // an integral float is a fine step count
}

}  // namespace
}  // namespace granvdw
