#pragma once
// Every number the phase classification rests on (physics.md section 6,
// docs/phases.md gives the reason for each default). The first group fixes
// what the evidence counts, the second where the decisions fall. A TOML file
// of `name = value` lines (all optional) or `name=value` flags override them.
#include <string>
#include <utility>
#include <vector>

namespace granvdw {

struct PhaseThresholds {
  // What the evidence counts.
  double phi_dense = 0.3;     // dense part: phi_loc >= phi_dense (the dense mode of physics.md 5)
  int aggregate_min = 10;     // gas: particles in aggregates of fewer than this many
  double q6_fcc_hcp = 0.53;   // a solid-like particle is fcc above this q6, hcp below
  int profile_modes = 4;      // Fourier modes k = 1..profile_modes of the x profile
  double wave_peak = 1.5;     // a z-profile peak rises above this multiple of the mean

  // The decisions.
  double gas_min = 0.03;              // below: no gas, every particle in an aggregate: a cluster
  double packed_phi_min = 0.58;       // dense-mode phi_pmax at or above: a packing
  double x_amplitude_min = 0.2;       // x-profile amplitude at or above: separated along x...
  double noise_factor = 4;            // ...and above this multiple of a uniform gas's amplitude
  double dense_min = 0.1;             // a plug needs at least this fraction in the dense part
  double crystalline_min = 0.5;       // crystalline fraction of the dense part at or above: PC-G
  double liquid_z_min = 1.0;          // homogeneous and mean Z at or above: liquid...
  double liquid_dense_min = 0.5;      // ...or this fraction in the dense part
  double wave_amplitude_min = 0.3;    // z-profile rms fluctuation at or above: a moving wave...
  double wave_frames_min = 0.5;       // ...and two or more z peaks in at least this fraction of frames
};

// `name = value` pairs of a TOML file; unknown names and non-numbers are
// errors naming the file and key.
PhaseThresholds load_thresholds(const std::string& path, PhaseThresholds base = {});
// "name=value" strings, as given on the command line.
void apply_thresholds(PhaseThresholds& t, const std::vector<std::string>& assignments);
// Every threshold by name, in declaration order (integers as doubles).
std::vector<std::pair<std::string, double>> threshold_values(const PhaseThresholds& t);
// All of them as TOML, for the record of a classification.
std::string to_toml(const PhaseThresholds& t);

}  // namespace granvdw
