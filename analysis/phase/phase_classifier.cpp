#include "phase/phase_classifier.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>

#include "granvdw/error.hpp"

namespace granvdw {
namespace {

// Peak positions of the phi_loc distribution (physics.md 5): random close
// packing and perfect fcc/hcp. Only used to remark on disagreement.
constexpr double kRcpPhi = 0.64, kCrystalPhi = 0.7405;

// A NaN value (a mean over an empty part) fails its criterion by a full
// threshold: it stands for "nothing there".
Criterion at_least(const char* quantity, double value, const char* name, double threshold) {
  const double v = std::isnan(value) ? 0 : value;
  return {quantity, ">=", name, value, threshold, (v - threshold) / threshold};
}
Criterion below(const char* quantity, double value, const char* name, double threshold) {
  const double v = std::isnan(value) ? threshold * 2 : value;
  return {quantity, "<", name, value, threshold, (threshold - v) / threshold};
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
  if (decide("cluster", true, {below("gas_fraction", e.gas_fraction, "gas_min", t_.gas_min)})) {
    phase_ = Phase::cluster;
  } else if (decide("separated", true,
                    {at_least("x_amplitude", e.x_amplitude,
                              x_threshold > t_.x_amplitude_min ? "noise_factor x_noise" : "x_amplitude_min",
                              x_threshold),
                     at_least("dense_fraction", e.dense_fraction, "dense_min", t_.dense_min)})) {
    if (!decide("packed", true, {at_least("phi_pmax", e.phi_pmax, "packed_phi_min", t_.packed_phi_min)}))
      phase_ = Phase::liquid_gas;
    else if (decide("crystalline", true,
                    {at_least("crystalline_fraction", e.crystalline_fraction, "crystalline_min",
                              t_.crystalline_min)}))
      phase_ = Phase::pc_gas;
    else
      phase_ = Phase::rcp_gas;
  } else if (decide("wave", true,
                    {at_least("wave_amplitude", e.wave_amplitude, "wave_amplitude_min", t_.wave_amplitude_min),
                     at_least("two_peak_frames", e.two_peak_frames, "wave_frames_min", t_.wave_frames_min)})) {
    phase_ = Phase::traveling_wave;
  } else if (decide("liquid", false,
                    {at_least("z_mean", e.z_mean, "liquid_z_min", t_.liquid_z_min),
                     at_least("dense_fraction", e.dense_fraction, "liquid_dense_min", t_.liquid_dense_min)})) {
    phase_ = Phase::homogeneous_liquid;
  } else {
    phase_ = Phase::homogeneous_gas;
  }

  nearest_decision_ = 0;
  for (std::size_t i = 1; i < decisions_.size(); ++i)
    if (std::fabs(decisions_[i].robustness) < std::fabs(decisions_[nearest_decision_].robustness))
      nearest_decision_ = i;
  margin_ = std::fabs(decisions_[nearest_decision_].robustness);

  const double middle = 0.5 * (kRcpPhi + kCrystalPhi);
  char buf[200];
  if (phase_ == Phase::pc_gas && e.phi_pmax < middle) {
    std::snprintf(buf, sizeof buf,
                  "most of the dense part is crystalline, but phi_pmax = %.3f still sits nearer random close "
                  "packing (0.64) than a crystal (0.74)",
                  e.phi_pmax);
    remarks_.emplace_back(buf);
  }
  if (phase_ == Phase::rcp_gas && e.phi_pmax >= middle) {
    std::snprintf(buf, sizeof buf,
                  "phi_pmax = %.3f is nearer a crystal (0.74) than random close packing (0.64), but only %.0f%% of "
                  "the dense part is crystalline",
                  e.phi_pmax, 100 * e.crystalline_fraction);
    remarks_.emplace_back(buf);
  }
}

const Criterion& PhaseClassifier::nearest() const {
  if (decisions_.empty()) fail("phase classification", "nothing classified yet");
  const Decision& d = decisions_[nearest_decision_];
  return d.criteria[d.deciding];
}

}  // namespace granvdw
