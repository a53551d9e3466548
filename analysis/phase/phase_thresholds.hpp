#pragma once
// Every number the phase classification rests on (docs/model.md section 6,
// docs/phases.md gives the reason for each default, with the thesis passage
// it comes from). The first group fixes what the evidence counts, the second
// where the decisions fall. A TOML file of `name = value` lines (all
// optional) or `name=value` flags override them.
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace granvdw {

struct PhaseThresholds {
  // What the evidence counts.
  double phi_dense = 0.3;               // dense part: phi_loc >= phi_dense (the dense mode of docs/model.md 5)
  int aggregate_min = 10;               // gas_fraction: particles in aggregates of fewer than this many
  double q6_fcc_hcp = 0.53;             // a solid-like particle is fcc above this q6, hcp below
  double q6_peak_window = 0.02;         // a q6 peak: the dense part's q6 within this of 0.485 / 0.575...
  double q6_peak_weight_min = 0.05;     // ...holding at least this share of the dense part
  int z_crystal = 11;                   // z12_fraction: dense particles with Z >= z_crystal (Z ~ 12)
  double rdf_max = 2.5;                 // g(r) range (diameters, clipped to the box)
  double rdf_min_search = 1.6;          // the first minimum of g(r) is sought up to this r (diameters)
  double shell_g_max = 1.0;             // a first shell: g(r) dips below this at its first minimum
  double swing_min = 1.0;               // plug motion: a swing is a retreat of at least this (diameters)
  double plug_concentration_min = 0.3;  // x motion only of a dense part this concentrated in x
  int profile_modes = 4;                // Fourier modes k = 1..profile_modes of the x profile
  double wave_peak = 1.5;               // a z-profile peak rises above this multiple of the mean

  // The decisions.
  double gas_phi_min = 1e-3;         // a gas: N_b = 0 filling fraction outside the dense part at least...
  double free_fraction_min = 0.02;   // ...and at least this share of the particles free (N_b = 0, not dense)
  double contact_z_min = 3.5;        // cohesive: the dense part held by contacts, mean Z (r_c) at least this...
  double dense_min = 0.1;            // ...and at least this fraction in the dense part...
  double aggregate_share_min = 0.5;  // ...or one contact network holding at least this share (never homogeneous)
  double packed_phi_min = 0.58;      // below this dense-mode phi_pmax a cohesive state is "loose" (a remark)
  double q6_sharp_min = 0.5;         // a q6 peak is sharp when it stands this far above its flanks
  double crystal_phi_min = 0.69;     // PC-G: dense-mode phi_pmax nearer 0.74 than 0.64...
  double z12_min = 0.05;             // ...and this share of the dense part at Z >= z_crystal
  double x_amplitude_min = 0.2;      // x-profile amplitude at or above: separated along x...
  double noise_factor = 4;           // ...and above this multiple of a uniform gas's amplitude
  double liquid_dense_min = 0.7;     // homogeneous liquid: at least this share at liquid density (dense part)...
  double liquid_gr_peak_min = 0.2;   // ...and a second g(r) peak of this height...
  double liquid_z_width_min = 2.0;   // ...or a Z distribution (to a first-shell minimum) this wide
  double wave_amplitude_min = 0.3;   // z-profile rms fluctuation at or above: a moving wave...
  double wave_frames_min = 0.5;      // ...and two or more z peaks in at least this fraction of frames
  int swings_min = 2;                // the plug oscillates: at least this many swings
};

// Integer-valued quantities (Z, xi) get one histogram bin per value 0..24,
// over [-0.5, 24.5), in every command.
inline constexpr std::size_t kCountBins = 25;

// The dense part of a frame (docs/model.md 5), the one definition every command uses.
inline bool in_dense_part(double phi_loc, double phi_dense = PhaseThresholds{}.phi_dense) {
  return phi_loc >= phi_dense;
}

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
