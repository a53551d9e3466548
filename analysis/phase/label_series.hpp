#pragma once
// A run's phase label over time: the run cut into windows of `window`
// seconds (the frames' own clock) that end on its last frame, each
// classified on its own, from the
// frames it holds (RunClassifier with --from/--until set to the window, no
// steady-state cut). It answers "RCP-G at 40 s, PC-G at 120 s" from one
// trajectory, and shows when a label settles (thesis fig. 5.1 follows the
// same run through time).
#include <cstdint>
#include <string>
#include <vector>

#include "phase/phase_classifier.hpp"
#include "phase/phase_evidence.hpp"
#include "phase/run_classifier.hpp"

namespace granvdw {

struct LabelWindow {
  double t0 = 0, t1 = 0;                       // s, the window [t0, t1)
  std::int64_t first_step = 0, last_step = 0;  // of the frames pooled
  std::size_t frames = 0;
  Phase phase = Phase::undecided;
  double margin = 0;
  std::string nearest;  // the quantity that sets the margin
  Evidence evidence;
};

class LabelSeries {
 public:
  // `options` as for one classification; its spacing applies within each
  // window (default there: window / 4, so that a window pools ~4 frames).
  LabelSeries(ClassifyOptions options, double window);

  void compute(const std::string& path);

  const std::vector<LabelWindow>& windows() const { return windows_; }
  // The CSV of the series: one row per window, the label, its margin and
  // the evidence the decisions read.
  std::string csv() const;

 private:
  ClassifyOptions options_;
  double window_;
  std::vector<LabelWindow> windows_;
};

}  // namespace granvdw
