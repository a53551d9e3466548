#pragma once
// The phase of one run (an H5MD file): read its parameters, find where its
// energy series became steady, pick independent frames of the steady part,
// pool their evidence and classify it. Files of other programs (no /parameters/config,
// no energy series) are classified from the frames selected, with a warning.
//
// Steady state: kinetic and potential (elastic + vdW + gravity) energy are
// tested separately (SteadyState, batches of one drive cycle); the steady
// part starts when both have settled. The thesis sees crystallisation set in
// when the potential energy converges, long after the total energy (5.2), so
// the potential energy is the stricter test.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "granvdw/config.hpp"
#include "granvdw/trajectory_reader.hpp"
#include "phase/phase_classifier.hpp"
#include "phase/phase_evidence.hpp"
#include "phase/phase_thresholds.hpp"
#include "pipeline.hpp"

namespace granvdw {

// From the run's stored configuration; NaN / empty where the file has none.
struct RunParameters {
  double amplitude_d = NAN;  // A/d
  // N (pi/6) d^3 / (lx ly L) of the run's N: runs started from another
  // run's frame store N, not the phi that gave it, so only this form
  // compares equal between the protocols of a sweep point.
  double filling_fraction = NAN;
  double restitution = NAN;                               // contact.restitution as configured
  double restitution_pair = NAN, restitution_wall = NAN;  // what the dashpots give a pair and a wall
  std::string damping_mass;                               // "reduced" or "particle" (contact_law.hpp)
  double hamaker = NAN;                                   // J, 0 when vdw.model = "off"
  double h0 = NAN, shift_c = NAN;  // m, 1: the well's inner cut-off and the shifted force's shape
  double U0 = NAN;                 // J, the well depth
  double gravity = NAN;            // m/s^2
  std::int64_t seed = -1;
  std::int64_t particles = 0;
  std::string init_mode, vdw_model;
};

// Frames pooled (thesis 4.2.1, "20 independent, steady-state snapshots"):
// up to `last` frames of the steady part, each at least `spacing` steps
// after the one before (frame_spacing.hpp), ending with the last frame. The
// spacing stands for the plug's correlation time, a time: unless given in
// steps it is `spacing_time` in the run's own steps (1e6 steps at the
// default 1e-6 s, 5e5 at 2e-6 s; the step from the frames' times, else the
// stored run.dt). When fewer than
// `min_frames` frames are that far apart, the last `last` frames of the
// steady part are pooled instead, with a warning that they are not
// independent.
struct ClassifyOptions {
  std::size_t last = 20;                   // frames to pool, at most
  std::optional<std::int64_t> spacing;     // steps between pooled frames, at least
  double spacing_time = 1.0;               // s, when `spacing` is not given
  std::size_t min_frames = 3;              // fewer independent frames: fall back, warn
  std::optional<std::int64_t> from_step;   // overrides the detected steady start
  std::optional<double> from_time;         // s, the same as a time (the frames' own clock)
  std::optional<std::int64_t> until_step;  // pool no frame after this step...
  std::optional<double> until_time;        // ...or after this time (s)
  std::optional<double> diameter;          // for files that do not store it (m)
  ReaderOptions input;                     // group, length unit, walls (the diameter: the one above)
  PhaseThresholds thresholds;
  AnalysisSettings analysis;
};

struct Steadiness {
  bool checked = false;  // the file has energy series to test
  bool steady = false;
  std::int64_t start_step = 0;        // where the steady part begins
  std::vector<std::string> drifting;  // "potential energy still drifting ..." lines
};

class RunClassifier {
 public:
  explicit RunClassifier(ClassifyOptions options = {});

  // Throws granvdw::Error naming the file for unreadable input.
  void compute(const std::string& path);

  const std::string& path() const { return path_; }
  const RunParameters& parameters() const { return parameters_; }
  const Steadiness& steadiness() const { return steadiness_; }
  const std::vector<std::int64_t>& frame_steps() const { return frame_steps_; }  // frames pooled
  std::int64_t spacing() const { return spacing_; }  // steps between pooled frames, at least, as applied
  const PhaseEvidence& evidence() const { return evidence_; }
  const PhaseClassifier& classifier() const { return classifier_; }
  // Everything a reader should know before trusting the label.
  const std::vector<std::string>& warnings() const { return warnings_; }

 private:
  // The steps of compute(), in this order.
  std::optional<Config> read_config(const TrajectoryReader& reader);
  std::int64_t spacing_steps(const TrajectoryReader& reader, const std::optional<Config>& config);
  std::vector<std::size_t> pooled_frames(const TrajectoryReader& reader);

  ClassifyOptions options_;
  std::string path_;
  RunParameters parameters_;
  Steadiness steadiness_;
  std::vector<std::int64_t> frame_steps_;
  std::int64_t spacing_ = 0;
  PhaseEvidence evidence_;
  PhaseClassifier classifier_;
  std::vector<std::string> warnings_;
};

}  // namespace granvdw
