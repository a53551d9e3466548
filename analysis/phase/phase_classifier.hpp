#pragma once
// The phase label of a run from its evidence (docs/model.md section 6, thesis
// chapter 4; every criterion, its reason and its thesis source in
// docs/phases.md). A short decision list:
//
//   cohesive?   z_dense >= contact_z_min (held by contacts), and either
//               dense_fraction >= dense_min or largest_aggregate >= aggregate_share_min
//     gas?        gas_phi >= gas_phi_min and free_fraction >= free_fraction_min
//                 no: cluster (whatever its packing: a young aggregate is loose)
//     crystal?    q6_sharpness >= q6_sharp_min and phi_pmax >= crystal_phi_min
//                 and z12_fraction >= z12_min: PC-G, else RCP-G
//   separated?  x_amplitude >= max(x_amplitude_min, noise_factor x_noise)
//     liquid part?  dense_fraction >= dense_min, and gas?: L-G, else undecided
//   dominated?  largest_aggregate >= aggregate_share_min: undecided (a network too loose for an aggregate)
//   wave?       wave_amplitude >= wave_amplitude_min and two_peak_frames >= wave_frames_min
//   liquid?     (gr_second_peak >= liquid_gr_peak_min or z_shell_width >= liquid_z_width_min)
//               and dense_fraction >= liquid_dense_min: homogeneous-liquid, else homogeneous-gas
//
// Consistency by construction (each a test): no "-G" label without a gas;
// no "homogeneous" label for a state one aggregate dominates or whose
// x-profile stands above the gas's noise; "cluster" for a cohesive state
// without gas; a liquid only where most particles are at liquid density and
// x is uniform. Evidence that fits no phase (a modulation along x without a
// dense part or without a gas) is "undecided", never a guess.
//
// L-G is the liquid-gas coexistence of the non-cohesive system (thesis 3.2),
// whose dense part is held by no contact network.
//
// Margin: each criterion's signed relative distance to its threshold,
// (value - threshold) / threshold for ">=" (the other way round for "<"),
// positive when it holds. A conjunction is as robust as its weakest
// criterion (min), a disjunction as its strongest (max); the margin is the
// smallest |robustness| of the decisions taken, i.e. roughly the relative
// change of one evidence quantity that would change the label. nearest()
// names that quantity.
#include <string>
#include <vector>

#include "phase/phase_evidence.hpp"
#include "phase/phase_thresholds.hpp"

namespace granvdw {

enum class Phase {
  cluster,
  rcp_gas,
  pc_gas,
  liquid_gas,
  homogeneous_gas,
  homogeneous_liquid,
  traveling_wave,
  undecided
};

// "cluster", "RCP-G", "PC-G", "L-G", "homogeneous-gas", "homogeneous-liquid",
// "traveling-wave", "undecided".
const char* to_string(Phase p);

struct Criterion {
  std::string quantity, relation, threshold_name;  // "gas_fraction", "<", "gas_min"
  double value = 0, threshold = 0;
  double distance = 0;  // signed, >= 0 when it holds
  bool holds() const { return distance >= 0; }
};

struct Decision {
  std::string question;  // "cluster", "separated", ...
  bool conjunction = true;
  std::vector<Criterion> criteria;
  double robustness = 0;     // signed, >= 0 when the answer is yes
  std::size_t deciding = 0;  // the criterion whose distance is the robustness
  // A part of a composite decision (shown in reports; the composite, not the
  // part, counts for the margin).
  bool part = false;
  bool answer() const { return robustness >= 0; }
};

class PhaseClassifier {
 public:
  explicit PhaseClassifier(const PhaseThresholds& t = {});

  void compute(const Evidence& e);

  Phase phase() const { return phase_; }
  double margin() const { return margin_; }
  // The criterion that sets the margin.
  const Criterion& nearest() const;
  // The decisions taken on the way to the label, in order.
  const std::vector<Decision>& decisions() const { return decisions_; }
  // Where two readings of the evidence disagree (sharp q6 peaks in a plug
  // whose phi_pmax still sits at random close packing), and a plug that
  // oscillates over the pooled frames (thesis 3.4.3).
  const std::vector<std::string>& remarks() const { return remarks_; }

 private:
  bool decide(std::string question, bool conjunction, std::vector<Criterion> criteria, bool part = false);
  Phase cohesive_phase(const Evidence& e);
  Phase dispersed_phase(const Evidence& e);
  bool has_gas(const Evidence& e);
  void add_remarks(const Evidence& e);

  PhaseThresholds t_;
  Phase phase_ = Phase::homogeneous_gas;
  double margin_ = 0;
  std::size_t nearest_decision_ = 0;
  std::vector<Decision> decisions_;
  std::vector<std::string> remarks_;
};

}  // namespace granvdw
