#include "phase/run_classifier.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "frame.hpp"
#include "granvdw/config.hpp"
#include "granvdw/error.hpp"
#include "granvdw/params.hpp"
#include "granvdw/trajectory_reader.hpp"
#include "phase/frame_spacing.hpp"
#include "phase/steady_state.hpp"

namespace granvdw {
namespace {

// Drive cycles an energy series must span before it can count as steady.
constexpr double kMinCycles = 10;

// The potential energy is the sum of the stored parts that exist.
std::optional<Series> potential_energy(const TrajectoryReader& r) {
  std::optional<Series> sum;
  for (const char* part : {"elastic_energy", "vdw_energy", "gravity_energy"}) {
    if (!r.has_series(part)) continue;
    Series s = r.series(part);
    if (s.width != 1) fail(r.path() + ": /observables/" + part, "must have one column, not " + std::to_string(s.width));
    if (!sum) {
      sum = std::move(s);
    } else {
      if (s.step != sum->step || s.value.size() != sum->value.size())
        fail(r.path() + ": /observables/" + part, "sampled at other steps than the rest");
      for (std::size_t i = 0; i < s.value.size(); ++i) sum->value[i] += s.value[i];
    }
  }
  return sum;
}

Steadiness test_steadiness(const TrajectoryReader& r, const std::optional<Config>& config) {
  Steadiness out;
  std::vector<std::pair<const char*, Series>> series;
  if (r.has_series("kinetic_energy")) series.emplace_back("kinetic energy", r.series("kinetic_energy"));
  if (!series.empty() && series.front().second.width != 1)
    fail(r.path() + ": /observables/kinetic_energy", "must have one column");
  if (auto p = potential_energy(r)) series.emplace_back("potential energy", std::move(*p));
  if (series.empty()) return out;
  out.checked = true;
  for (auto& [name, s] : series) {
    const std::size_t n = s.value.size();
    // Samples per drive cycle; without a known frequency SteadyState falls
    // back to batches of n/20.
    std::size_t per_cycle = n;
    if (config && n > 1 && s.time.back() > s.time.front()) {
      const double dt = (s.time.back() - s.time.front()) / static_cast<double>(n - 1);
      per_cycle = static_cast<std::size_t>(std::max(1L, std::lround(1.0 / (config->drive.frequency * dt))));
    }
    SteadyState test(per_cycle);
    test.compute(s.step, s.value);
    char buf[240];
    // Batches shorter than a drive cycle follow the drive, not the state: a
    // verdict needs kMinCycles whole cycles (the thesis's runs have 5000).
    const double cycles = static_cast<double>(n) / static_cast<double>(per_cycle);
    if (config && cycles < kMinCycles) {
      std::snprintf(buf, sizeof buf, "%s: %.1f drive cycles are too few to tell (at least %.0f needed)", name, cycles,
                    kMinCycles);
      out.drifting.emplace_back(buf);
    } else if (test.too_short()) {
      std::snprintf(buf, sizeof buf, "%s: %zu samples are too few to tell (at least %zu batches needed)", name, n,
                    SteadyState::kMinBatches);
      out.drifting.emplace_back(buf);
    } else if (!test.steady()) {
      std::snprintf(buf, sizeof buf,
                    "%s still drifting: %+.3g J (%+.1f%%) between the halves of its last %zu batches of %zu samples",
                    name, test.drift(), 100 * test.drift() / std::fabs(test.steady_mean()),
                    test.batches() - test.truncated_batches(), test.batch_size());
      out.drifting.emplace_back(buf);
    }
    out.start_step = std::max(out.start_step, test.start_step());
  }
  out.steady = out.drifting.empty();
  return out;
}

RunParameters parameters_of(const Config& c) {
  const Params p = derive(c);
  RunParameters r;
  r.amplitude_d = c.drive.amplitude;
  r.filling_fraction = p.system.filling_fraction;
  r.restitution = c.contact.restitution;
  r.restitution_pair = p.contact.eps_pair;
  r.restitution_wall = p.contact.eps_wall;
  r.damping_mass = to_string(c.contact.damping_mass);
  r.hamaker = c.vdw.model == VdwModel::off ? 0 : c.vdw.hamaker;
  r.h0 = c.vdw.h0;
  r.shift_c = c.vdw.shift_c;
  r.U0 = p.vdw.U0;
  r.gravity = c.gravity.g;
  r.seed = static_cast<std::int64_t>(c.init.seed);
  r.particles = p.system.n;
  r.init_mode = to_string(c.init.mode);
  r.vdw_model = to_string(c.vdw.model);
  return r;
}

}  // namespace

RunClassifier::RunClassifier(ClassifyOptions options)
    : options_(std::move(options)), evidence_(options_.thresholds), classifier_(options_.thresholds) {
  if (options_.last == 0) fail("classify", "--last must be at least 1");
  if (options_.spacing && *options_.spacing < 0) fail("classify", "--spacing must not be negative");
  if (!(options_.spacing_time >= 0)) fail("classify", "--spacing-time must not be negative");
}

void RunClassifier::compute(const std::string& path) {
  path_ = path;
  warnings_.clear();
  frame_steps_.clear();
  parameters_ = {};
  ReaderOptions how = options_.input;
  how.diameter = options_.diameter;  // the length unit of a file in reduced units
  const auto opened = open_trajectory(path, how);
  const TrajectoryReader& reader = *opened;
  warnings_ = reader.warnings();
  if (reader.n_frames() == 0) fail(path, "holds no complete frame");

  const std::optional<Config> config = read_config(reader);
  std::optional<double> d = options_.diameter;
  if (!d) d = reader.diameter();
  if (!d && config) d = config->particles.diameter;
  if (!d) fail(path, "stores no particle diameter; give it (--diameter)");

  spacing_ = spacing_steps(reader, config);
  steadiness_ = test_steadiness(reader, config);
  for (const std::string& s : steadiness_.drifting) warnings_.push_back("not steady: " + s);
  const std::vector<std::size_t> chosen = pooled_frames(reader);

  FrameAnalysis analysis(options_.analysis);
  evidence_.reset();
  for (std::size_t i : chosen) {
    const Frame f = load_frame(reader, i, *d);
    analysis.compute(f);
    evidence_.accumulate(f, analysis);
    frame_steps_.push_back(f.step);
  }
  if (evidence_.first_shell().too_small())
    warnings_.emplace_back(
        "the box is too small for g(r) to its second peak: no Z to the first minimum, no liquid "
        "evidence from g(r)");
  classifier_.compute(evidence_.evidence());
  for (const std::string& r : classifier_.remarks()) warnings_.push_back(r);
}

// The run's stored configuration, and its parameters, where readable.
std::optional<Config> RunClassifier::read_config(const TrajectoryReader& reader) {
  std::optional<Config> config;
  if (auto text = reader.config_text(); text && !text->empty()) {
    try {
      config = parse_config(*text, path_ + ": /parameters/config");
      parameters_ = parameters_of(*config);
    } catch (const Error& e) {
      warnings_.push_back(std::string("stored configuration not readable, run parameters unknown: ") + e.what());
    }
  } else {
    warnings_.emplace_back(detect_format(path_) == TrajectoryFormat::lammps_dump
                               ? "a LAMMPS dump stores no run parameters (A, phi, the model): they are unknown"
                               : "no /parameters/config: run parameters unknown");
  }
  return config;
}

// The spacing in the run's steps: as given, else spacing_time over the step
// the frames' times show (a dump's own units too), else the stored run.dt.
std::int64_t RunClassifier::spacing_steps(const TrajectoryReader& reader, const std::optional<Config>& config) {
  if (options_.spacing) return *options_.spacing;
  const std::size_t last = reader.n_frames() - 1;
  double dt = NAN;
  if (last > 0 && reader.step(last) > reader.step(0) && reader.time(last) > reader.time(0))
    dt = (reader.time(last) - reader.time(0)) / static_cast<double>(reader.step(last) - reader.step(0));
  else if (config)
    dt = config->run.dt;
  if (!(dt > 0)) {
    warnings_.emplace_back(
        "the file tells no time step (no frame times, no stored run.dt): frames pooled 1000000 steps apart, "
        "1 s only if dt = 1e-6 s (give --spacing in steps)");
    return 1000000;
  }
  return std::llround(options_.spacing_time / dt);
}

// The frames to pool: independent frames at or after the steady start (or
// the given start), and not after the given end.
std::vector<std::size_t> RunClassifier::pooled_frames(const TrajectoryReader& reader) {
  std::size_t nf = reader.n_frames();
  const bool given = options_.from_step || options_.from_time;
  std::int64_t start = options_.from_step    ? *options_.from_step
                       : steadiness_.checked ? steadiness_.start_step
                                             : reader.step(0);
  if (options_.until_step || options_.until_time) {
    while (nf > 0 && ((options_.until_step && reader.step(nf - 1) > *options_.until_step) ||
                      (options_.until_time && reader.time(nf - 1) > *options_.until_time)))
      --nf;
    if (nf == 0) fail(path_, "holds no frame before the end asked for (--until)");
  }
  if (options_.from_time) {
    std::size_t i = 0;
    while (i < nf && reader.time(i) < *options_.from_time) ++i;
    start = i < nf ? reader.step(i) : reader.step(nf - 1) + 1;
  }
  std::vector<std::int64_t> steps(nf);
  for (std::size_t i = 0; i < nf; ++i) steps[i] = reader.step(i);
  std::size_t first = nf;
  while (first > 0 && steps[first - 1] >= start) --first;
  char buf[320];
  if (first == nf) {
    if (given) fail(path_, "holds no frame between the start and the end asked for (--from, --until)");
    std::snprintf(buf, sizeof buf, "no frame at or after step %lld; classified from the last frames",
                  static_cast<long long>(start));
    warnings_.emplace_back(buf);
    first = 0;
  }
  std::vector<std::size_t> chosen = spaced_frames(steps, first, spacing_, options_.last);
  if (chosen.size() < std::min(options_.min_frames, options_.last)) {
    const std::size_t begin = std::max(first, nf > options_.last ? nf - options_.last : 0);
    std::snprintf(buf, sizeof buf,
                  "only %zu frame(s) of the steady part (steps %lld to %lld) lie %lld or more steps apart "
                  "(--spacing, the plug's correlation time); pooled the last %zu frames instead, which are not "
                  "independent",
                  chosen.size(), static_cast<long long>(steps[first]), static_cast<long long>(steps[nf - 1]),
                  static_cast<long long>(spacing_), nf - begin);
    warnings_.emplace_back(buf);
    chosen.clear();
    for (std::size_t i = begin; i < nf; ++i) chosen.push_back(i);
    // The report states the spacing the pooled frames have, not the one asked for.
    spacing_ = chosen.size() > 1 ? steps[chosen[1]] - steps[chosen[0]] : 0;
    for (std::size_t k = 2; k < chosen.size(); ++k)
      spacing_ = std::min(spacing_, steps[chosen[k]] - steps[chosen[k - 1]]);
  } else if (chosen.size() < options_.last && first > 0) {
    std::snprintf(buf, sizeof buf, "only %zu frames at or after step %lld are %lld or more steps apart (asked for %zu)",
                  chosen.size(), static_cast<long long>(start), static_cast<long long>(spacing_), options_.last);
    warnings_.emplace_back(buf);
  }
  if (!steadiness_.checked && !given)
    warnings_.emplace_back("no energy series: steady state not checked; classified from " +
                           std::to_string(chosen.size()) + " frames at the end");
  return chosen;
}

}  // namespace granvdw
