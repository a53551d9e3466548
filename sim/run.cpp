#include "run.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>

#include "checkpoint.hpp"
#include "cost.hpp"
#include "granvdw/error.hpp"
#include "granvdw/h5md_writer.hpp"
#include "granvdw/log.hpp"
#include "granvdw/version.hpp"
#include "granvdw/xdmf_writer.hpp"
#include "guard.hpp"
#include "init.hpp"
#include "output_lock.hpp"
#include "progress.hpp"
#include "signals.hpp"
#include "simulation.hpp"

namespace granvdw {
namespace {

const std::vector<SeriesSpec>& observables() {
  static const std::vector<SeriesSpec> s = {
      {"kinetic_energy", "J"}, {"elastic_energy", "J"}, {"vdw_energy", "J"},        {"gravity_energy", "J"},
      {"total_energy", "J"},   {"wall_work", "J"},      {"dissipated_energy", "J"}, {"pair_contacts", ""},
      {"wall_contacts", ""},   {"bonds", ""},           {"max_overlap", ""},
  };
  return s;
}

std::vector<double> row(const Thermo& t) {
  return {t.kinetic,
          t.elastic,
          t.vdw,
          t.gravity,
          t.total,
          t.wall_work,
          t.dissipated,
          static_cast<double>(t.pair_contacts),
          static_cast<double>(t.wall_contacts),
          static_cast<double>(t.bonds),
          t.max_overlap};
}

// Keys a resumed run may change: its length and what it writes.
bool may_change_on_resume(const std::string& key) { return key == "run.steps" || key.rfind("output.", 0) == 0; }

Checkpoint snapshot(const Simulation& sim, const std::string& config_toml, const std::string& rng) {
  return Checkpoint{sim.state(), sim.verlet().ref_x(), sim.verlet().ref_y(), sim.verlet().ref_z(), config_toml, rng};
}

// Into an existing one: copy-assignment keeps the vectors' storage.
void take_snapshot(Checkpoint& c, const Simulation& sim) {
  c.state = sim.state();
  c.ref_x = sim.verlet().ref_x();
  c.ref_y = sim.verlet().ref_y();
  c.ref_z = sim.verlet().ref_z();
}

std::string join(const std::vector<std::string>& v) {
  std::string out;
  for (const auto& k : v) out += (out.empty() ? "" : ", ") + k;
  return out;
}

// The trajectory a checkpoint is to continue must be the same run, with the
// same particles, and hold the rows up to the checkpoint. Read only: on any
// fault the file is left as it was.
void check_trajectory(const std::string& traj, const std::string& ckpt_path, const Checkpoint& c, const Config& saved,
                      const Config& cfg) {
  const TrajectorySummary t = H5mdWriter::inspect(traj);
  const std::int64_t s = c.state.step;
  if (t.n != c.state.size())
    fail(ckpt_path, "holds N = " + std::to_string(c.state.size()) + " particles but the trajectory " + traj + " has " +
                        std::to_string(t.n) + " per frame");
  const Config written = parse_config(t.config_toml, traj + " /parameters/config");
  std::vector<std::string> bad;
  for (const auto& key : differing_keys(written, saved))
    if (!may_change_on_resume(key)) bad.push_back(key);
  if (!bad.empty())
    fail(ckpt_path, "belongs to another run than " + traj + ": their configurations differ in " + join(bad));
  if (t.velocities != cfg.output.velocities)
    fail("output.velocities", std::string("must stay ") + (t.velocities ? "true" : "false") + " when resuming " + traj +
                                  (t.velocities ? ", which has velocities" : ", which has none"));
  auto rows_reach = [&](const std::vector<std::int64_t>& steps, std::int64_t every_then, std::int64_t every_now,
                        const char* what) {
    const std::int64_t every = std::max(every_then, every_now);
    if (steps.empty() || every <= 0) return;
    if (steps.front() > s)
      fail(ckpt_path, "is at step " + std::to_string(s) + ", before the first " + what + " of " + traj + " (step " +
                          std::to_string(steps.front()) + ")");
    if (s - steps.back() > every)
      fail(ckpt_path, "is at step " + std::to_string(s) + " but the " + what + "s of " + traj + " end at step " +
                          std::to_string(steps.back()) + ", more than one interval (" + std::to_string(every) +
                          " steps) earlier: rows in between would be missing");
  };
  rows_reach(t.frame_steps, written.output.snapshot_every, cfg.output.snapshot_every, "frame");
  rows_reach(t.thermo_steps, written.output.thermo_every, cfg.output.thermo_every, "thermo row");
}

// Where a run starts: its configuration (a resumed run's as checkpointed, with
// the new length and output), its first state and what it continues.
struct Start {
  Config cfg;
  State initial;
  std::string rng_state, origin;
  std::optional<Checkpoint> ckpt;
  bool new_file = true;  // no trajectory to append to
};

// A resumed run: the checkpoint must belong to this configuration (but for
// run.steps and output.*) and to the trajectory it continues, if there is one.
// A checkpoint without its trajectory (a run carried to another machine as its
// checkpoint alone) continues into a new trajectory that starts at the checkpoint.
Start resumed_start(const RunOptions& opt, const Config& requested, const std::string& ckpt_path) {
  if (!std::filesystem::exists(opt.output) && !std::filesystem::exists(ckpt_path))
    fail(opt.output, "no trajectory and no checkpoint " + ckpt_path + " to resume");
  Start st;
  st.new_file = !std::filesystem::exists(opt.output);
  st.ckpt = read_checkpoint(ckpt_path);
  const Config saved = parse_config(st.ckpt->config_toml, ckpt_path);
  std::vector<std::string> bad;
  for (const auto& key : differing_keys(saved, requested)) {
    const bool n_from_file = saved.init.mode == InitMode::file && key.rfind("system.", 0) == 0;
    if (!may_change_on_resume(key) && !n_from_file) bad.push_back(key);
  }
  if (!bad.empty())
    fail(opt.config_path,
         "differs from the checkpointed run in " + join(bad) + " (only run.steps and output.* may change on --resume)");
  st.cfg = saved;
  st.cfg.run.steps = requested.run.steps;
  st.cfg.output = requested.output;
  validate_checkpoint(ckpt_path, *st.ckpt, derive(st.cfg), st.cfg.run.steps);
  if (!st.new_file) check_trajectory(opt.output, ckpt_path, *st.ckpt, saved, st.cfg);
  st.initial = st.ckpt->state;
  st.rng_state = st.ckpt->rng_state;
  st.origin = "resumed from " + ckpt_path + " at step " + std::to_string(st.initial.step) +
              (st.new_file ? " into a new trajectory" : "");
  return st;
}

// A new run: its initial state as the configuration asks (N is a start file's).
Start fresh_start(const RunOptions& opt, Config cfg) {
  if (std::filesystem::exists(opt.output) && !opt.force)
    fail(opt.output, "exists; refusing to overwrite a trajectory (use --force, or --resume to continue it)");
  InitialState init = make_initial_state(cfg, derive(cfg));
  if (cfg.init.mode == InitMode::file) {
    cfg.system.n_particles = static_cast<std::int64_t>(init.state.size());
    cfg.system.filling_fraction.reset();
  }
  Start st;
  st.cfg = std::move(cfg);
  st.initial = std::move(init.state);
  st.rng_state = init.rng_state;
  st.origin = init.description;
  return st;
}

H5mdLayout output_layout(const Simulation& sim, const Params& p, const Config& cfg, const std::string& config_toml) {
  H5mdLayout layout;
  layout.n = sim.state().size();
  layout.lx = p.slab.lx;
  layout.ly = p.slab.ly;
  layout.lz = p.slab.L;
  layout.velocities = cfg.output.velocities;
  layout.double_precision = cfg.output.double_precision;
  layout.config_toml = config_toml;
  layout.observables = observables();
  // The model as the run used it (docs/model.md), so that tables of runs at
  // other wells or dashpot conventions describe themselves.
  const double e_vib = 0.5 * p.particles.m * std::pow(p.drive.amplitude * p.drive.omega, 2);
  layout.derived = {{"particle_mass", p.particles.m, "kg"},
                    {"mu_pair", p.contact.mu_pair, "kg s-1"},
                    {"mu_wall", p.contact.mu_wall, "kg s-1"},
                    {"restitution_pair", p.contact.eps_pair, "1"},
                    {"restitution_wall", p.contact.eps_wall, "1"},
                    {"contact_time", p.contact.t_contact, "s"},
                    {"U0", p.vdw.U0, "J"},
                    {"A_s", p.vdw.A_s, "J m"},
                    {"E_vib", e_vib, "J"},
                    {"filling_fraction", p.system.filling_fraction, "1"}};
  layout.damping_mass = to_string(p.contact.convention);
  return layout;
}

// The stepping loop from the first step to the last: output at its cadence,
// checkpoints, signals and the guard.
class Loop {
 public:
  Loop(Simulation& sim, H5mdWriter& out, const Config& cfg, const RunOptions& opt, const std::string& ckpt_path,
       const std::string& config_toml, const std::string& rng_state, bool resumed)
      : sim_(sim),
        out_(out),
        cfg_(cfg),
        opt_(opt),
        ckpt_path_(ckpt_path),
        config_toml_(config_toml),
        rng_state_(rng_state),
        first_(sim.step()),
        progress_(first_, cfg.run.steps, sim.state().size(), !opt.quiet, opt.progress_every),
        ckpt_step_(resumed ? first_ : -1),
        good_{{}, {}, {}, {}, config_toml, rng_state} {}

  // Returns the exit code; throws Error on a fault, naming the checkpoint kept.
  int run() {
    try {
      while (step()) {
      }
      if (!fault_.empty()) stop_on_fault();
      out_.close();
    } catch (const Error& e) {
      if (!fault_.empty()) throw;
      std::string what = e.what();
      if (ckpt_step_ >= 0)
        what += "; the checkpoint " + ckpt_path_ + " of step " + std::to_string(ckpt_step_) + " is kept";
      throw Error(what);
    }
    return exit_code_;
  }

  std::int64_t first() const { return first_; }
  Progress& progress() { return progress_; }

 private:
  static bool due(std::int64_t n, std::int64_t every) { return every > 0 && n % every == 0; }

  void checkpoint(const Checkpoint& c) {
    write_checkpoint(ckpt_path_, c);
    ckpt_step_ = c.state.step;
  }

  // Step n: checkpoint, signal, output as due, then on to n + 1. Returns
  // false when the run ends here (the last step, a signal or a fault).
  bool step() {
    const auto& o = cfg_.output;
    const std::int64_t last = cfg_.run.steps;
    const std::int64_t n = sim_.step();
    const int sig = signals::pending();
    const bool checkpoint_due = n != first_ && due(n, o.checkpoint_every);
    if (checkpoint_due || sig != 0 || n == last) {  // never a non-finite checkpoint
      if (auto bad = non_finite_particle(sim_.state())) {
        fault_ = *bad;
        return false;
      }
    }
    if (checkpoint_due) checkpoint(snapshot(sim_, config_toml_, rng_state_));
    if (sig != 0) {
      checkpoint(snapshot(sim_, config_toml_, rng_state_));
      progress_.finish();
      log::warn("interrupted by signal " + std::to_string(sig) + " at step " + std::to_string(n) +
                "; checkpoint written, continue with --resume");
      exit_code_ = 128 + sig;
      return false;
    }
    const bool thermo = due(n, o.thermo_every), frame = due(n, o.snapshot_every);
    if (!thermo && !frame && n != last) {
      sim_.advance();
      progress_.update(n, sim_.time());
      return true;
    }
    if ((thermo || frame) && !measure()) return false;
    write_output(n, thermo, frame);
    if (n == last) {
      checkpoint(snapshot(sim_, config_toml_, rng_state_));
      return false;
    }
    sim_.move();
    progress_.update(n, sim_.time());
    return true;
  }

  // Measures step n; false on a fault, else the state is the last good one.
  bool measure() {
    sim_.compute(true);
    if (auto bad = find_fault(sim_)) {
      fault_ = *bad;
      return false;
    }
    take_snapshot(good_, sim_);
    have_good_ = true;
    return true;
  }

  void write_output(std::int64_t n, bool thermo, bool frame) {
    const Thermo& t = sim_.thermo();
    if (thermo) out_.write_observables(n, t.time, row(t));
    if (frame) {
      const auto f = sim_.frame_by_id();
      out_.write_frame(n, t.time, f[0].data(), f[1].data(), f[2].data(), f[3].data(), f[4].data(), f[5].data(), t.zlo,
                       t.zhi);
    }
  }

  // A fault stops the run with the last good state as its checkpoint.
  [[noreturn]] void stop_on_fault() {
    progress_.finish();
    out_.close();
    std::string what = "step " + std::to_string(sim_.step()) + ": " + fault_ + "; run stopped";
    if (have_good_) {
      checkpoint(good_);
      what += ", the checkpoint " + ckpt_path_ + " holds the last good state (step " +
              std::to_string(good_.state.step) + ")";
    } else {
      what += " (no earlier good state to checkpoint)";
    }
    fail(opt_.output, what);
  }

  Simulation& sim_;
  H5mdWriter& out_;
  const Config& cfg_;
  const RunOptions& opt_;
  const std::string &ckpt_path_, &config_toml_, &rng_state_;
  const std::int64_t first_;
  Progress progress_;
  int exit_code_ = 0;
  std::int64_t ckpt_step_;  // of the checkpoint on disk
  // The state of the last measured step that passed the guard: what a
  // stopped run leaves as its checkpoint.
  Checkpoint good_;
  bool have_good_ = false;
  std::string fault_;
};

void report(Loop& loop, const Simulation& sim) {
  loop.progress().finish();
  const double secs = loop.progress().elapsed();
  char buf[256];
  std::snprintf(buf, sizeof buf, "done: %lld steps in %.2f s, %.3g particle-steps/s, %lld neighbour-list builds",
                static_cast<long long>(sim.step() - loop.first()), secs,
                loop.progress().particle_steps_per_second(sim.step()), static_cast<long long>(sim.verlet().builds()));
  log::info(buf);
}

}  // namespace

int run(const RunOptions& opt) {
  h5::skip_exit_close();
  log::set_quiet(opt.quiet);
  Config requested = load_config(opt.config_path, opt.overrides);
  if (opt.threads > 0) omp_set_num_threads(opt.threads);
  if (opt.output.empty()) fail("-o", "an output trajectory is required");
  const std::string ckpt_path = checkpoint_path(opt.output);
  // Before anything of a previous run is read or replaced.
  std::optional<OutputLock> lock;
  if (!opt.dry_run) lock.emplace(opt.output);

  Start st = opt.resume ? resumed_start(opt, requested, ckpt_path) : fresh_start(opt, std::move(requested));
  const Params p = derive(st.cfg);
  const std::string config_toml = to_toml(st.cfg);
  log::info(std::string("granvdw-sim ") + kVersion + "  config " + opt.config_path + "  ->  " + opt.output);
  const int threads = omp_get_max_threads();
  log::info(describe(p) + "  threads             = " + std::to_string(threads) +
            "\n  initial state       = " + st.origin + "\n" +
            describe(run_cost(st.cfg, p.system.n, st.ckpt ? st.ckpt->state.step : 0, threads), threads));
  if (opt.dry_run) return 0;

  Simulation sim(st.cfg, std::move(st.initial));
  if (st.ckpt) sim.restore_list(st.ckpt->ref_x, st.ckpt->ref_y, st.ckpt->ref_z);
  const H5mdLayout layout = output_layout(sim, p, st.cfg, config_toml);
  H5mdWriter out = st.new_file ? H5mdWriter::create(opt.output, layout, opt.force)
                               : H5mdWriter::append(opt.output, layout, sim.step() - 1);
  if (!st.ckpt && std::filesystem::exists(ckpt_path)) std::filesystem::remove(ckpt_path);

  signals::install();
  Loop loop(sim, out, st.cfg, opt, ckpt_path, config_toml, st.rng_state, st.ckpt.has_value());
  const int exit_code = loop.run();
  xdmf::refresh_beside(opt.output);  // for ParaView, which reads no H5MD
  report(loop, sim);
  return exit_code;
}

}  // namespace granvdw
