// Configuration: parsing, overrides, validation messages, exact round trip.
#include <gtest/gtest.h>

#include <cmath>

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
  EXPECT_EQ(p.system.n, 18090);
  EXPECT_NEAR(p.particles.m, 1.598e-9, 0.001e-9);
  EXPECT_NEAR(p.contact.mu_pair, 1.340e-6, 0.001e-6);
  EXPECT_NEAR(p.contact.t_contact, 1.257e-4, 0.001e-4);
  EXPECT_NEAR(p.contact.eps_wall, 0.928, 0.0005);
  EXPECT_NEAR(p.vdw.U0, 2.333e-15, 0.0005e-15);  // h0 = 0.2 nm
  EXPECT_EQ(c.vdw.model, VdwModel::shifted);
}

TEST(Config, WallRestitutionSetsItsOwnDashpot) {
  const Config c = parse_config("[contact]\nwall_restitution = 0.9\n", "t");
  EXPECT_NEAR(derive(c).contact.mu_wall, 1.895e-6, 0.001e-6);
  EXPECT_NEAR(derive(c).contact.eps_wall, 0.9, 1e-12);
}

// The two readings of the thesis's calibration (contact_law.hpp): with the
// particle mass, eps = 0.9 converts into the dashpot that gives a wall
// exactly 0.9, and a pair (reduced mass m/2, so gamma twice as large) less.
TEST(Config, DampingMassNamesTheReadingOfTheThesisCalibration) {
  const Params reduced = derive(parse_config("", "t"));
  const Params particle = derive(parse_config("[contact]\ndamping_mass = \"particle\"\n", "t"));
  EXPECT_EQ(reduced.contact.convention, DampingMass::reduced);
  EXPECT_NEAR(reduced.contact.mu_pair, 1.340e-6, 0.001e-6);
  EXPECT_EQ(reduced.contact.eps_pair, 0.9);
  EXPECT_NEAR(reduced.contact.eps_wall, 0.928, 0.001);
  EXPECT_EQ(particle.contact.convention, DampingMass::particle);
  EXPECT_NEAR(particle.contact.mu_pair, 1.895e-6, 0.001e-6);
  EXPECT_EQ(particle.contact.mu_wall, particle.contact.mu_pair);  // one mu (thesis eq. 2.5)
  EXPECT_NEAR(particle.contact.eps_wall, 0.9, 1e-12);
  EXPECT_NEAR(particle.contact.eps_pair, 0.8615, 0.0001);
  // The same model as the two restitutions given by hand.
  const Params by_hand = derive(parse_config("[contact]\nrestitution = 0.8615\nwall_restitution = 0.9\n", "t"));
  EXPECT_NEAR(by_hand.contact.mu_pair / particle.contact.mu_pair, 1, 1e-4);
  EXPECT_NEAR(by_hand.contact.mu_wall / particle.contact.mu_wall, 1, 1e-12);
  // It survives the round trip through the stored configuration.
  EXPECT_EQ(
      parse_config(to_toml(parse_config("[contact]\ndamping_mass = \"particle\"\n", "t")), "t").contact.damping_mass,
      DampingMass::particle);
  EXPECT_THROW(parse_config("[contact]\ndamping_mass = \"pair\"\n", "t"), Error);
}

TEST(Config, OverridesApplyAfterTheFileAndAcceptBareWords) {
  const Config c = parse_config("[drive]\namplitude = 0.3\n", "t",
                                {"drive.amplitude=0.5", "vdw.model=off", "system.n_particles=100"});
  EXPECT_EQ(c.drive.amplitude, 0.5);
  EXPECT_EQ(c.vdw.model, VdwModel::off);
  EXPECT_EQ(derive(c).system.n, 100);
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

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

TEST(Config, NonFiniteNumbersAreRefusedForEveryKey) {
  for (const char* key : {"particles.diameter", "contact.stiffness", "vdw.hamaker", "vdw.h0", "box.lx",
                          "drive.frequency", "gravity.g", "gravity.ramp_time", "init.speed", "run.dt"}) {
    const std::string k(key), sec = k.substr(0, k.find('.')), name = k.substr(k.find('.') + 1);
    for (const char* v : {"inf", "-inf", "nan"}) {
      SCOPED_TRACE(k + " = " + v);
      EXPECT_TRUE(has(error_of("[" + sec + "]\n" + name + " = " + v + "\n"), "test.toml: " + k + ": must be a finite"));
      EXPECT_TRUE(has(error_of("", {k + "=" + v}), "--set " + k + "=" + v + ": " + k + ": must be a finite"));
    }
  }
  Config c;  // validate() guards configurations built in code too
  c.vdw.hamaker = std::nan("");
  EXPECT_THROW(validate(c, "code"), Error);
}

TEST(Config, MessagesNameWhereTheValueCameFrom) {
  const std::string text = "[drive]\nfrequency = 50\n";
  EXPECT_TRUE(has(error_of(text, {"drive.frequency=-1"}), "--set drive.frequency=-1: drive.frequency: must be >= 0"));
  EXPECT_TRUE(has(error_of("[drive]\nfrequency = -1\n"), "test.toml: drive.frequency: must be >= 0"));
  // A --set that makes a file's value bad: the --set is named.
  EXPECT_TRUE(has(error_of("[vdw]\nh0 = 1e-10\n", {"vdw.range=1e-10"}), "--set vdw.range=1e-10: vdw.range: 1e-10 m"));
  EXPECT_TRUE(has(error_of("[vdw]\nh0 = 1e-4\n"), "test.toml: vdw.h0: 0.0001 m must be below the vdW range"));
}

TEST(Config, StepsPerCollisionBlameTheKeyGivenLast) {
  EXPECT_TRUE(has(error_of("[contact]\nstiffness = 1e6\n"), "contact.stiffness: gives a collision time"));
  EXPECT_TRUE(has(error_of("[contact]\nstiffness = 1e6\n[run]\ndt = 1e-6\n"), "run.dt: dt = 1e-06 s gives only"));
  EXPECT_TRUE(
      has(error_of("[run]\ndt = 1e-6\n", {"particles.density=1"}), "--set particles.density=1: particles.density"));
  EXPECT_TRUE(has(error_of("[run]\ndt = 2e-5\n"), "test.toml: run.dt: dt = 2e-05 s gives only 6.3 steps"));
}

TEST(Config, DerivedLimits) {
  EXPECT_TRUE(has(error_of("[system]\nfilling_fraction = 1e-9\n"), "system.filling_fraction: gives N = 0 particles"));
  EXPECT_TRUE(has(error_of("[system]\nn_particles = 200_000_000\n"), "system.n_particles: at most 1e+08"));
  EXPECT_TRUE(has(error_of("[box]\nly = 1e7\n"), "box.ly: must be at most 1e+06 d"));
  EXPECT_TRUE(has(error_of("[init]\nspeed = 5.0\n"), "init.speed: 5 m/s would compress a contact by 4.04 d"));
  EXPECT_TRUE(has(error_of("[contact]\nstiffness = 1e-6\n"), "contact.stiffness: the wall speed"));
  EXPECT_TRUE(has(error_of("[drive]\namplitude = 0\nfrequency = 1e5\n"), "drive.frequency: the drive period"));
  EXPECT_TRUE(has(error_of("[gravity]\ng = -1e5\n"), "gravity.g: g = -100000 m/s^2 gives a sphere falling"));
  EXPECT_EQ(error_of("[gravity]\ng = 9.81\n[drive]\namplitude = 0.8\nfrequency = 200\n"), "");
  EXPECT_TRUE(has(error_of("[vdw]\nmodel = \"original\"\nhamaker = 1e-17\nh0 = 1e-12\n"),
                  "vdw.hamaker: gives a vdW force at contact of 29.1667 N"));
  EXPECT_EQ(error_of("[vdw]\nmodel = \"original\"\n"), "");  // docs/model.md 2.2: 0.67 d, allowed
  // With init.mode = "file" N is the file's, whatever the filling fraction gives.
  EXPECT_EQ(error_of("[init]\nmode = \"file\"\nfrom = \"x.h5\"\n[box]\nlx = 1e6\nly = 1e6\n"), "");
}

TEST(Config, OverrideSetsOneKeyToOneValue) {
  EXPECT_TRUE(has(error_of("", {"drive.amplitude=0.5\nbox.lx=3"}),
                  "--set drive.amplitude=0.5\\nbox.lx=3: contains a control character"));
  EXPECT_TRUE(has(error_of("", {"drive.amplitude=0.5\r[box]"}), "contains a control character"));
  Config c = parse_config("", "t", {"drive.amplitude=0.5 # [box] lx = 3", " init.from = my \"odd\" = run.h5 "});
  EXPECT_EQ(c.drive.amplitude, 0.5);
  EXPECT_EQ(c.box.lx, Config{}.box.lx);
  EXPECT_EQ(c.init.from, "my \"odd\" = run.h5");
  EXPECT_TRUE(has(error_of("", {"drive.amplitude=1e400"}), "drive.amplitude: 1e400 is out of range"));
  EXPECT_TRUE(has(error_of("", {"run.steps=18446744073709551616"}), "run.steps: 18446744073709551616 is out of range"));
}

TEST(Config, ConfigurationPathsThatAreNoFile) {
  auto load_error = [](const std::string& path) {
    try {
      load_config(path);
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_TRUE(has(load_error(GRANVDW_SOURCE_DIR "/data"), "data: is a directory"));
  EXPECT_TRUE(has(load_error(GRANVDW_SOURCE_DIR "/data/none.toml"), "cannot open configuration file: No such file"));
}

}  // namespace
}  // namespace granvdw
