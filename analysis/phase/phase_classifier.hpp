#pragma once
// The phase label of a run from its evidence (physics.md section 6, thesis
// chapter 4; every criterion, its reason and its thesis source in
// docs/phases.md). A short decision tree:
//
//   packed?     dense_fraction >= dense_min and z_dense >= packed_z_min
//               and phi_pmax >= packed_phi_min          (a plug or cluster; Z >= 6)
//     gas?        gas_phi >= gas_phi_min                 (the q6 = 0 / N_b = 0 peak; no: cluster)
//     crystal?    q6_sharpness >= q6_sharp_min and phi_pmax >= crystal_phi_min
//                 and z12_fraction >= z12_min: PC-G, else RCP-G
//   separated?  x_amplitude >= max(x_amplitude_min, noise_factor x_noise)
//               and dense_fraction >= dense_min: L-G
//   wave?       wave_amplitude >= wave_amplitude_min and two_peak_frames >= wave_frames_min
//   liquid?     gr_second_peak >= liquid_gr_peak_min  or  z_shell_width >= liquid_z_width_min
//               homogeneous-liquid, else homogeneous-gas
//
// L-G is the liquid-gas coexistence of the non-cohesive system (thesis 3.2),
// whose dense part never reaches random close packing.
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

enum class Phase { cluster, rcp_gas, pc_gas, liquid_gas, homogeneous_gas, homogeneous_liquid, traveling_wave };

// "cluster", "RCP-G", "PC-G", "L-G", "homogeneous-gas", "homogeneous-liquid",
// "traveling-wave".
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
  double robustness = 0;  // signed, >= 0 when the answer is yes
  std::size_t deciding = 0;  // the criterion whose distance is the robustness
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
  bool decide(std::string question, bool conjunction, std::vector<Criterion> criteria);

  PhaseThresholds t_;
  Phase phase_ = Phase::homogeneous_gas;
  double margin_ = 0;
  std::size_t nearest_decision_ = 0;
  std::vector<Decision> decisions_;
  std::vector<std::string> remarks_;
};

}  // namespace granvdw
