#pragma once
// Run configuration: a TOML file plus `--set section.key=value` overrides.
// Box lengths, drive amplitude and neighbour skin are in units of the
// diameter d (as in the thesis); everything else is SI.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "granvdw/contact_law.hpp"  // DampingMass

namespace granvdw {

enum class VdwModel { shifted, original, off };
enum class InitMode { random, file, crystal };
enum class Lattice { fcc, hcp };

struct Config {
  struct {
    double diameter = 70e-6;  // m
    double density = 8900;    // kg/m^3
  } particles;
  struct {
    double stiffness = 0.5;                  // N/m, pairs and walls
    double restitution = 0.9;                // pairs
    std::optional<double> wall_restitution;  // default: wall dashpot = pair dashpot
    DampingMass damping_mass = DampingMass::reduced;
  } contact;
  struct {
    VdwModel model = VdwModel::shifted;
    double hamaker = 8.0e-20;     // J
    std::optional<double> range;  // m, surface gap of the cut-off; default d/4
    double h0 = 2e-10;            // m, inner cut-off (sets U0): calibrated, docs/validation.md
    double shift_c = 100;         // shape of the shifted force, range d/c
  } vdw;
  struct {
    double lx = 160, ly = 20, lz = 18.5;  // d; lz is the wall gap L
  } box;
  struct {
    double amplitude = 0.46;  // d
    double frequency = 50;    // Hz
  } drive;
  struct {
    std::optional<double> filling_fraction = 0.16;
    std::optional<std::int64_t> n_particles;
  } system;
  struct {
    double g = 0;          // m/s^2 along -z
    double ramp_time = 0;  // s, linear ramp from 0 to g
  } gravity;
  struct {
    InitMode mode = InitMode::random;
    std::uint64_t seed = 1;
    std::optional<double> speed;  // m/s; default A 2 pi f
    std::string from;             // H5MD file for mode "file"
    std::int64_t frame = -1;      // Python-style index into its frames
    Lattice lattice = Lattice::fcc;
    double crystal_fraction = 0.5;  // of N, for mode "crystal"
  } init;
  struct {
    double dt = 1e-6;  // s
    std::int64_t steps = 100000;
  } run;
  struct {
    double skin = 0.1;  // d, Verlet-list skin
  } neighbor;
  struct {
    std::int64_t snapshot_every = 5000;  // 0: no frames
    std::int64_t thermo_every = 1000;
    std::int64_t checkpoint_every = 1000000;  // 0: only at the end
    bool velocities = true;
    bool double_precision = false;  // positions as float64 instead of float32
  } output;
};

// Reads `path`, applies `overrides` ("section.key=value"), validates.
// Throws granvdw::Error naming the file or key and the reason.
Config load_config(const std::string& path, const std::vector<std::string>& overrides = {});
Config parse_config(const std::string& toml_text, const std::string& source_name,
                    const std::vector<std::string>& overrides = {});

// Physical sanity of a complete configuration (also run by load_config).
void validate(const Config& c, const std::string& source_name);

// Every key, resolved, as TOML: stored in outputs and checkpoints.
std::string to_toml(const Config& c);

// Names of keys whose values differ (as written by to_toml).
std::vector<std::string> differing_keys(const Config& a, const Config& b);

const char* to_string(VdwModel m);
const char* to_string(InitMode m);
const char* to_string(Lattice l);
const char* to_string(DampingMass m);

}  // namespace granvdw
