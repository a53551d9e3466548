#pragma once
// The command-line options of a classification, shared by the classify and
// table commands of granvdw-analyze and the Python module's classify(); the
// phase library (analysis/phase) knows nothing of the command line.
#include <CLI/CLI.hpp>
#include <omp.h>

#include <string>
#include <vector>

#include "options.hpp"
#include "phase/phase_thresholds.hpp"
#include "phase/run_classifier.hpp"

namespace granvdw {

struct ClassifyCli {
  ClassifyOptions options;
  std::string diameter;               // as for --diameter of the other commands
  std::string thresholds_file;
  std::vector<std::string> thresholds;  // name=value
  std::int64_t from_step = -1;
  std::int64_t spacing = -1;  // steps; -1: from spacing_time
  int threads = 0;
};

inline void add_classify_options(CLI::App& cmd, ClassifyCli& o) {
  cmd.add_option("--last", o.options.last, "pool at most LAST frames of the steady part")
      ->capture_default_str()
      ->check(usage::positive());
  cmd.add_option("--spacing", o.spacing,
                 "steps between pooled frames, at least (0: consecutive frames; default: --spacing-time in the "
                 "run's steps)")
      ->check(usage::non_negative());
  cmd.add_option("--spacing-time", o.options.spacing_time,
                 "time between pooled frames, at least, in s (the plug's correlation time)")
      ->capture_default_str()
      ->check(usage::non_negative());
  cmd.add_option("--min-frames", o.options.min_frames,
                 "fewer frames that far apart: pool the last LAST frames instead, with a warning")
      ->capture_default_str()
      ->check(usage::positive());
  cmd.add_option("--from-step", o.from_step,
                 "take the steady part to start at this step instead of detecting it from the energies");
  cmd.add_option("--thresholds", o.thresholds_file, "TOML file of thresholds (name = value; docs/phases.md)");
  cmd.add_option("--threshold", o.thresholds, "override one threshold, name=value (repeatable)")
      ->allow_extra_args(false);
  cmd.add_option("--diameter", o.diameter,
                 "particle diameter when the file stores none, in metres or with a unit (70e-6, 70um)");
  cmd.add_option("--rc", o.options.analysis.rc, "neighbour cut-off r_c in units of the diameter")
      ->capture_default_str()
      ->check(usage::positive());
  cmd.add_option("--dc", o.options.analysis.d_c, "connection threshold d_c on d_6(i, j)")
      ->capture_default_str()
      ->check(usage::between(-1.0, 1.0));
  cmd.add_option("--xi-min", o.options.analysis.xi_min, "solid-like when xi >= XI_MIN")
      ->capture_default_str()
      ->check(usage::non_negative());
  cmd.add_option("--threads", o.threads, "OpenMP threads (default: all cores)")->check(usage::thread_count());
}

// The options with the thresholds file and flags applied (file first).
inline ClassifyOptions resolve(const ClassifyCli& o) {
  ClassifyOptions r = o.options;
  if (!o.thresholds_file.empty()) r.thresholds = load_thresholds(o.thresholds_file, r.thresholds);
  apply_thresholds(r.thresholds, o.thresholds);
  if (o.from_step >= 0) r.from_step = o.from_step;
  if (o.spacing >= 0) r.spacing = o.spacing;
  if (!o.diameter.empty()) r.diameter = parse_length(o.diameter, "--diameter");
  if (o.threads > 0) omp_set_num_threads(o.threads);
  return r;
}

}  // namespace granvdw
