#include "phase/phase_classifier.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>

#include "granvdw/error.hpp"

namespace granvdw {
namespace {

// Peak positions of the phi_loc distribution (physics.md 5): random close
// packing and perfect fcc/hcp. Only used in remarks.
constexpr double kRcpPhi = 0.64, kCrystalPhi = 0.7405;
// "Only just past" crystal_phi_min: within one phi_loc histogram bin.
constexpr double kNearPhi = 0.01;

// A NaN value (a mean over an empty part) fails its criterion by a full
// threshold: it stands for "nothing there".
Criterion at_least(const char* quantity, double value, const char* name, double threshold) {
  const double v = std::isnan(value) ? 0 : value;
  return {quantity, ">=", name, value, threshold, (v - threshold) / threshold};
}

}  // namespace

const char* to_string(Phase p) {
  switch (p) {
    case Phase::cluster: return "cluster";
    case Phase::rcp_gas: return "RCP-G";
    case Phase::pc_gas: return "PC-G";
    case Phase::liquid_gas: return "L-G";
    case Phase::homogeneous_gas: return "homogeneous-gas";
    case Phase::homogeneous_liquid: return "homogeneous-liquid";
    case Phase::traveling_wave: return "traveling-wave";
  }
  return "?";
}

PhaseClassifier::PhaseClassifier(const PhaseThresholds& t) : t_(t) {}

bool PhaseClassifier::decide(std::string question, bool conjunction, std::vector<Criterion> criteria) {
  Decision d{std::move(question), conjunction, std::move(criteria)};
  for (std::size_t i = 1; i < d.criteria.size(); ++i) {
    const double a = d.criteria[i].distance, b = d.criteria[d.deciding].distance;
    if (conjunction ? a < b : a > b) d.deciding = i;
  }
  d.robustness = d.criteria[d.deciding].distance;
  decisions_.push_back(std::move(d));
  return decisions_.back().answer();
}

void PhaseClassifier::compute(const Evidence& e) {
  if (e.frames == 0) fail("phase classification", "no frames were analysed");
  decisions_.clear();
  remarks_.clear();

  const double x_threshold = std::max(t_.x_amplitude_min, t_.noise_factor * e.x_noise);
  const bool packed = decide("packed", true,
                             {at_least("dense_fraction", e.dense_fraction, "dense_min", t_.dense_min),
                              at_least("z_dense", e.z_dense, "packed_z_min", t_.packed_z_min),
                              at_least("phi_pmax", e.phi_pmax, "packed_phi_min", t_.packed_phi_min)});
  if (packed) {
    if (!decide("gas", true, {at_least("gas_phi", e.gas_phi, "gas_phi_min", t_.gas_phi_min)}))
      phase_ = Phase::cluster;
    else if (decide("crystal", true,
                    {at_least("q6_sharpness", e.q6_sharpness, "q6_sharp_min", t_.q6_sharp_min),
                     at_least("phi_pmax", e.phi_pmax, "crystal_phi_min", t_.crystal_phi_min),
                     at_least("z12_fraction", e.z12_fraction, "z12_min", t_.z12_min)}))
      phase_ = Phase::pc_gas;
    else
      phase_ = Phase::rcp_gas;
  } else if (decide("separated", true,
                    {at_least("x_amplitude", e.x_amplitude,
                              x_threshold > t_.x_amplitude_min ? "noise_factor x_noise" : "x_amplitude_min",
                              x_threshold),
                     at_least("dense_fraction", e.dense_fraction, "dense_min", t_.dense_min)})) {
    phase_ = Phase::liquid_gas;
  } else if (decide("wave", true,
                    {at_least("wave_amplitude", e.wave_amplitude, "wave_amplitude_min", t_.wave_amplitude_min),
                     at_least("two_peak_frames", e.two_peak_frames, "wave_frames_min", t_.wave_frames_min)})) {
    phase_ = Phase::traveling_wave;
  } else if (decide("liquid", false,
                    {at_least("gr_second_peak", e.shell.second_peak, "liquid_gr_peak_min", t_.liquid_gr_peak_min),
                     at_least("z_shell_width", e.z_shell_width, "liquid_z_width_min", t_.liquid_z_width_min)})) {
    phase_ = Phase::homogeneous_liquid;
  } else {
    phase_ = Phase::homogeneous_gas;
  }

  nearest_decision_ = 0;
  for (std::size_t i = 1; i < decisions_.size(); ++i)
    if (std::fabs(decisions_[i].robustness) < std::fabs(decisions_[nearest_decision_].robustness))
      nearest_decision_ = i;
  margin_ = std::fabs(decisions_[nearest_decision_].robustness);

  char buf[400];
  const bool sharp = e.q6_sharpness >= t_.q6_sharp_min;
  if (phase_ == Phase::rcp_gas && sharp) {
    std::snprintf(buf, sizeof buf,
                  "sharp q6 peaks in the dense part (hcp %.0f%%, fcc %.0f%%, sharpness %.2f), but phi_pmax = %.3f "
                  "and %.0f%% at Z >= %d: crystal nuclei in a random close packed plug (thesis 5.1, near the "
                  "RCP-G/PC-G boundary)",
                  100 * e.q6_hcp.weight, 100 * e.q6_fcc.weight, e.q6_sharpness, e.phi_pmax, 100 * e.z12_fraction,
                  t_.z_crystal);
    remarks_.emplace_back(buf);
  }
  if (phase_ == Phase::pc_gas && e.phi_pmax < t_.crystal_phi_min + kNearPhi) {
    std::snprintf(buf, sizeof buf,
                  "phi_pmax = %.3f is only just past crystal_phi_min %.3f: the dense mode sits between random close "
                  "packing (%.2f) and a crystal (%.2f)",
                  e.phi_pmax, t_.crystal_phi_min, kRcpPhi, kCrystalPhi);
    remarks_.emplace_back(buf);
  }
  if (packed) {
    for (const auto& [axis, m] : {std::pair{"x", e.plug.x}, std::pair{"z", e.plug.z}}) {
      if (!m.oscillates) continue;
      std::snprintf(buf, sizeof buf,
                    "the plug oscillates along %s: its centre swings %d times, amplitude %.2f d, over the %zu "
                    "pooled frames; averages over them may show spurious effects (thesis 3.4.3, fig. 3.8)",
                    axis, m.swings, m.amplitude, e.plug.frames);
      remarks_.emplace_back(buf);
    }
  }
}

const Criterion& PhaseClassifier::nearest() const {
  if (decisions_.empty()) fail("phase classification", "nothing classified yet");
  const Decision& d = decisions_[nearest_decision_];
  return d.criteria[d.deciding];
}

}  // namespace granvdw
