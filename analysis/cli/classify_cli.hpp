#pragma once
// The command-line options of a classification, shared by the classify and
// table commands of granvdw-analyze and the Python module's classify(); the
// phase library (analysis/phase) knows nothing of the command line.
#include <omp.h>
#include <CLI/CLI.hpp>

#include <cmath>
#include <string>
#include <vector>

#include "granvdw/error.hpp"

#include "options.hpp"
#include "phase/phase_thresholds.hpp"
#include "phase/run_classifier.hpp"

namespace granvdw {

struct ClassifyCli {
  ClassifyOptions options;
  std::string diameter;  // as for --diameter of the other commands
  std::string thresholds_file;
  std::vector<std::string> thresholds;  // name=value
  std::int64_t from_step = -1;
  std::string from, until;                // steps, or seconds with an "s"
  std::string walls, length_unit, group;  // as for the other commands (options.hpp)
  std::int64_t spacing = -1;              // steps; -1: from spacing_time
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
  cmd.add_option("--from", o.from,
                 "pool no frame before this step, or time with an s (40s); replaces the steady-state cut");
  cmd.add_option("--until", o.until, "pool no frame after this step, or time with an s (60s)");
  cmd.add_option("--thresholds", o.thresholds_file, "TOML file of thresholds (name = value; docs/phases.md)");
  cmd.add_option("--threshold", o.thresholds, "override one threshold, name=value (repeatable)")
      ->allow_extra_args(false);
  cmd.add_option("--diameter", o.diameter,
                 "particle diameter when the file stores none, in metres or with a unit (70e-6, 70um)");
  cmd.add_option("--walls", o.walls,
                 "ZLO,ZHI: the wall planes in the file's length unit, instead of the box bounds in z (a LAMMPS "
                 "dump whose box covers the walls' stroke)");
  cmd.add_option("--length-unit", o.length_unit, "length unit of a LAMMPS dump (m, um, si, lj, ...)");
  cmd.add_option("--group", o.group, "H5MD particles group (default: the file's only one)");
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

// A bound of --from/--until: a step count, or a time in s ("40s", "2.5e1 s").
struct FrameBound {
  std::optional<std::int64_t> step;
  std::optional<double> time;
};
inline FrameBound parse_bound(std::string v, const std::string& option) {
  FrameBound b;
  while (!v.empty() && v.back() == ' ') v.pop_back();
  const bool seconds = !v.empty() && v.back() == 's';
  if (seconds) v.pop_back();
  std::size_t used = 0;
  double x = NAN;
  try {
    x = std::stod(v, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  while (used < v.size() && v[used] == ' ') ++used;
  if (used == 0 || used != v.size() || !std::isfinite(x) || x < 0)
    fail(option + " " + v, "expected a step count (2000000) or a time in seconds (40s)");
  if (seconds) {
    b.time = x;
  } else {
    if (std::floor(x) != x || x > 9e18) fail(option + " " + v, "a step count must be a whole number (or give s)");
    b.step = static_cast<std::int64_t>(x);
  }
  return b;
}

// The options with the thresholds file and flags applied (file first).
inline ClassifyOptions resolve(const ClassifyCli& o) {
  ClassifyOptions r = o.options;
  if (!o.thresholds_file.empty()) r.thresholds = load_thresholds(o.thresholds_file, r.thresholds);
  apply_thresholds(r.thresholds, o.thresholds);
  if (o.from_step >= 0) r.from_step = o.from_step;
  if (!o.from.empty()) {
    const FrameBound b = parse_bound(o.from, "--from");
    r.from_step = b.step;
    r.from_time = b.time;
  }
  if (!o.until.empty()) {
    const FrameBound b = parse_bound(o.until, "--until");
    r.until_step = b.step;
    r.until_time = b.time;
  }
  if (o.spacing >= 0) r.spacing = o.spacing;
  if (!o.diameter.empty()) r.diameter = parse_length(o.diameter, "--diameter");
  r.input.group = o.group;
  if (!o.length_unit.empty()) r.input.length_unit = o.length_unit;
  if (!o.walls.empty()) r.input.walls = parse_walls(o.walls, "--walls");
  if (o.threads > 0) omp_set_num_threads(o.threads);
  return r;
}

}  // namespace granvdw
