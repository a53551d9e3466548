#include "phase/phase_classifier.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>

#include "granvdw/error.hpp"

namespace granvdw {
namespace {

// Peak positions of the phi_loc distribution (docs/model.md 5): random close
// packing and perfect fcc/hcp. Only used in remarks.
constexpr double kRcpPhi = 0.64, kCrystalPhi = 0.7405;

// Mean contacts of a jammed packing of frictionless spheres (isostatic):
// a cohesive dense part far below it is still loose. Only used in remarks.
constexpr double kRcpZ = 5;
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
    case Phase::cluster:
      return "cluster";
    case Phase::rcp_gas:
      return "RCP-G";
    case Phase::pc_gas:
      return "PC-G";
    case Phase::liquid_gas:
      return "L-G";
    case Phase::homogeneous_gas:
      return "homogeneous-gas";
    case Phase::homogeneous_liquid:
      return "homogeneous-liquid";
    case Phase::traveling_wave:
      return "traveling-wave";
    case Phase::undecided:
      return "undecided";
  }
  return "?";
}

PhaseClassifier::PhaseClassifier(const PhaseThresholds& t) : t_(t) {}

bool PhaseClassifier::decide(std::string question, bool conjunction, std::vector<Criterion> criteria, bool part) {
  Decision d{std::move(question), conjunction, std::move(criteria)};
  d.part = part;
  for (std::size_t i = 1; i < d.criteria.size(); ++i) {
    const double a = d.criteria[i].distance, b = d.criteria[d.deciding].distance;
    if (conjunction ? a < b : a > b) d.deciding = i;
  }
  d.robustness = d.criteria[d.deciding].distance;
  decisions_.push_back(std::move(d));
  return decisions_.back().answer();
}

bool PhaseClassifier::has_gas(const Evidence& e) {
  return decide("gas", true,
                {at_least("gas_phi", e.gas_phi, "gas_phi_min", t_.gas_phi_min),
                 at_least("free_fraction", e.free_fraction, "free_fraction_min", t_.free_fraction_min)});
}

// A cohesive state: a cluster, or a plug beside a gas.
Phase PhaseClassifier::cohesive_phase(const Evidence& e) {
  if (!has_gas(e)) return Phase::cluster;
  if (decide("crystal", true,
             {at_least("q6_sharpness", e.q6_sharpness, "q6_sharp_min", t_.q6_sharp_min),
              at_least("phi_pmax", e.phi_pmax, "crystal_phi_min", t_.crystal_phi_min),
              at_least("z12_fraction", e.z12_fraction, "z12_min", t_.z12_min)}))
    return Phase::pc_gas;
  return Phase::rcp_gas;
}

// No aggregate holds the state together: a coexistence of the non-cohesive
// kind, a wave, or homogeneous.
Phase PhaseClassifier::dispersed_phase(const Evidence& e) {
  const double x_threshold = std::max(t_.x_amplitude_min, t_.noise_factor * e.x_noise);
  if (decide("separated", true,
             {at_least("x_amplitude", e.x_amplitude,
                       x_threshold > t_.x_amplitude_min ? "noise_factor x_noise" : "x_amplitude_min", x_threshold)})) {
    const bool dense =
        decide("liquid part", true, {at_least("dense_fraction", e.dense_fraction, "dense_min", t_.dense_min)});
    if (dense && has_gas(e)) return Phase::liquid_gas;
    remarks_.emplace_back(dense ? "modulated along x with a dense part but no gas beside it: no phase fits"
                                : "modulated along x without a dense part: no phase fits");
    return Phase::undecided;
  }
  if (decide("dominated", true,
             {at_least("largest_aggregate", e.largest_aggregate, "aggregate_share_min", t_.aggregate_share_min)})) {
    remarks_.emplace_back(
        "one contact network holds most particles, but its dense part has too few contacts for "
        "an aggregate (mean Z below contact_z_min): neither a cohesive state nor a fluid");
    return Phase::undecided;
  }
  if (decide("wave", true,
             {at_least("wave_amplitude", e.wave_amplitude, "wave_amplitude_min", t_.wave_amplitude_min),
              at_least("two_peak_frames", e.two_peak_frames, "wave_frames_min", t_.wave_frames_min)}))
    return Phase::traveling_wave;
  if (decide("liquid order", false,
             {at_least("gr_second_peak", e.shell.second_peak, "liquid_gr_peak_min", t_.liquid_gr_peak_min),
              at_least("z_shell_width", e.z_shell_width, "liquid_z_width_min", t_.liquid_z_width_min)}) &&
      decide("liquid density", true,
             {at_least("dense_fraction", e.dense_fraction, "liquid_dense_min", t_.liquid_dense_min)}))
    return Phase::homogeneous_liquid;
  return Phase::homogeneous_gas;
}

void PhaseClassifier::compute(const Evidence& e) {
  if (e.frames == 0) fail("phase classification", "no frames were analysed");
  decisions_.clear();
  remarks_.clear();

  // Cohesive: a dense part held together by contacts, large enough to be
  // a plug or an aggregate. The composite stands on the deciding criterion
  // of each part.
  decide("contacts", true, {at_least("z_dense", e.z_dense, "contact_z_min", t_.contact_z_min)}, true);
  decide("extent", false,
         {at_least("dense_fraction", e.dense_fraction, "dense_min", t_.dense_min),
          at_least("largest_aggregate", e.largest_aggregate, "aggregate_share_min", t_.aggregate_share_min)},
         true);
  const Decision &contacts = decisions_[0], &extent = decisions_[1];
  const bool cohesive =
      decide("cohesive", true, {contacts.criteria[contacts.deciding], extent.criteria[extent.deciding]});
  phase_ = cohesive ? cohesive_phase(e) : dispersed_phase(e);

  nearest_decision_ = decisions_.size();
  for (std::size_t i = 0; i < decisions_.size(); ++i)
    if (!decisions_[i].part &&
        (nearest_decision_ == decisions_.size() ||
         std::fabs(decisions_[i].robustness) < std::fabs(decisions_[nearest_decision_].robustness)))
      nearest_decision_ = i;
  margin_ = std::fabs(decisions_[nearest_decision_].robustness);
  add_remarks(e);
}

void PhaseClassifier::add_remarks(const Evidence& e) {
  char buf[400];
  const bool cohesive = phase_ == Phase::cluster || phase_ == Phase::rcp_gas || phase_ == Phase::pc_gas;
  const bool loose = !(e.phi_pmax >= t_.packed_phi_min) || !(e.z_dense >= kRcpZ);
  if (cohesive && loose) {
    std::snprintf(buf, sizeof buf,
                  "loose: the aggregate holds %.0f%% of the particles but its dense part is not yet random close "
                  "packed (phi_pmax %.3f, mean Z %.2f within r_c): a young aggregate that compacts with time "
                  "(docs/model.md 6)",
                  100 * e.largest_aggregate, e.phi_pmax, e.z_dense);
    remarks_.emplace_back(buf);
  }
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
  if (cohesive) {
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
