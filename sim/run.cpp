#include "run.hpp"

#include <omp.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <optional>

#include "checkpoint.hpp"
#include "granvdw/error.hpp"
#include "granvdw/h5md_writer.hpp"
#include "granvdw/log.hpp"
#include "granvdw/version.hpp"
#include "guard.hpp"
#include "granvdw/xdmf_writer.hpp"
#include "init.hpp"
#include "output_lock.hpp"
#include "progress.hpp"
#include "signals.hpp"
#include "simulation.hpp"

namespace granvdw {
namespace {

const std::vector<SeriesSpec>& observables() {
  static const std::vector<SeriesSpec> s = {
      {"kinetic_energy", "J"}, {"elastic_energy", "J"},   {"vdw_energy", "J"},      {"gravity_energy", "J"},
      {"total_energy", "J"},   {"wall_work", "J"},        {"dissipated_energy", "J"}, {"pair_contacts", ""},
      {"wall_contacts", ""},   {"bonds", ""},             {"max_overlap", ""},
  };
  return s;
}

std::vector<double> row(const Thermo& t) {
  return {t.kinetic, t.elastic, t.vdw, t.gravity, t.total, t.wall_work, t.dissipated,
          static_cast<double>(t.pair_contacts), static_cast<double>(t.wall_contacts),
          static_cast<double>(t.bonds), t.max_overlap};
}

// Keys a resumed run may change: its length and what it writes.
bool may_change_on_resume(const std::string& key) {
  return key == "run.steps" || key.rfind("output.", 0) == 0;
}

Checkpoint snapshot(const Simulation& sim, const std::string& config_toml, const std::string& rng) {
  return Checkpoint{sim.state(), sim.verlet().ref_x(), sim.verlet().ref_y(), sim.verlet().ref_z(), config_toml,
                    rng};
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
void check_trajectory(const std::string& traj, const std::string& ckpt_path, const Checkpoint& c,
                      const Config& saved, const Config& cfg) {
  const TrajectorySummary t = H5mdWriter::inspect(traj);
  const std::int64_t s = c.state.step;
  if (t.n != c.state.size())
    fail(ckpt_path, "holds N = " + std::to_string(c.state.size()) + " particles but the trajectory " + traj +
                        " has " + std::to_string(t.n) + " per frame");
  const Config written = parse_config(t.config_toml, traj + " /parameters/config");
  std::vector<std::string> bad;
  for (const auto& key : differing_keys(written, saved))
    if (!may_change_on_resume(key)) bad.push_back(key);
  if (!bad.empty())
    fail(ckpt_path, "belongs to another run than " + traj + ": their configurations differ in " + join(bad));
  if (t.velocities != cfg.output.velocities)
    fail("output.velocities", std::string("must stay ") + (t.velocities ? "true" : "false") + " when resuming " +
                                  traj + (t.velocities ? ", which has velocities" : ", which has none"));
  auto rows_reach = [&](const std::vector<std::int64_t>& steps, std::int64_t every_then, std::int64_t every_now,
                        const char* what) {
    const std::int64_t every = std::max(every_then, every_now);
    if (steps.empty() || every <= 0) return;
    if (steps.front() > s)
      fail(ckpt_path, "is at step " + std::to_string(s) + ", before the first " + what + " of " + traj +
                          " (step " + std::to_string(steps.front()) + ")");
    if (s - steps.back() > every)
      fail(ckpt_path, "is at step " + std::to_string(s) + " but the " + what + "s of " + traj + " end at step " +
                          std::to_string(steps.back()) + ", more than one interval (" + std::to_string(every) +
                          " steps) earlier: rows in between would be missing");
  };
  rows_reach(t.frame_steps, written.output.snapshot_every, cfg.output.snapshot_every, "frame");
  rows_reach(t.thermo_steps, written.output.thermo_every, cfg.output.thermo_every, "thermo row");
}

}  // namespace

int run(const RunOptions& opt) {
  h5::skip_exit_close();
  log::set_quiet(opt.quiet);
  Config cfg = load_config(opt.config_path, opt.overrides);
  if (opt.threads > 0) omp_set_num_threads(opt.threads);
  if (opt.output.empty()) fail("-o", "an output trajectory is required");
  const std::string ckpt_path = checkpoint_path(opt.output);
  // Before anything of a previous run is read or replaced.
  std::optional<OutputLock> lock;
  if (!opt.dry_run) lock.emplace(opt.output);

  State initial;
  std::string rng_state, origin;
  std::optional<Checkpoint> ckpt;
  bool new_file = true;
  if (opt.resume) {
    // A checkpoint without its trajectory (a run carried to another machine as its
    // checkpoint alone) continues into a new trajectory that starts at the checkpoint.
    if (!std::filesystem::exists(opt.output) && !std::filesystem::exists(ckpt_path))
      fail(opt.output, "no trajectory and no checkpoint " + ckpt_path + " to resume");
    new_file = !std::filesystem::exists(opt.output);
    ckpt = read_checkpoint(ckpt_path);
    const Config saved = parse_config(ckpt->config_toml, ckpt_path);
    std::vector<std::string> bad;
    for (const auto& key : differing_keys(saved, cfg)) {
      const bool n_from_file = saved.init.mode == InitMode::file && key.rfind("system.", 0) == 0;
      if (!may_change_on_resume(key) && !n_from_file) bad.push_back(key);
    }
    if (!bad.empty())
      fail(opt.config_path, "differs from the checkpointed run in " + join(bad) +
                                " (only run.steps and output.* may change on --resume)");
    const Config requested = cfg;
    cfg = saved;
    cfg.run.steps = requested.run.steps;
    cfg.output = requested.output;
    validate_checkpoint(ckpt_path, *ckpt, derive(cfg), cfg.run.steps);
    if (!new_file) check_trajectory(opt.output, ckpt_path, *ckpt, saved, cfg);
    initial = ckpt->state;
    rng_state = ckpt->rng_state;
    origin = "resumed from " + ckpt_path + " at step " + std::to_string(initial.step) +
             (new_file ? " into a new trajectory" : "");
  } else {
    if (std::filesystem::exists(opt.output) && !opt.force)
      fail(opt.output, "exists; refusing to overwrite a trajectory (use --force, or --resume to continue it)");
    InitialState init = make_initial_state(cfg, derive(cfg));
    if (cfg.init.mode == InitMode::file) {  // N is the file's
      cfg.system.n_particles = static_cast<std::int64_t>(init.state.size());
      cfg.system.filling_fraction.reset();
    }
    initial = std::move(init.state);
    rng_state = init.rng_state;
    origin = init.description;
  }
  const Params p = derive(cfg);
  const std::string config_toml = to_toml(cfg);

  log::info(std::string("granvdw-sim ") + kVersion + "  config " + opt.config_path + "  ->  " + opt.output);
  log::info(describe(p) + "  threads             = " + std::to_string(omp_get_max_threads()) +
            "\n  initial state       = " + origin);
  if (opt.dry_run) return 0;

  Simulation sim(cfg, std::move(initial));
  if (ckpt) sim.verlet().build_from(ckpt->ref_x, ckpt->ref_y, ckpt->ref_z, sim.box());

  H5mdLayout layout;
  layout.n = sim.state().size();
  layout.lx = p.slab.lx;
  layout.ly = p.slab.ly;
  layout.lz = p.slab.L;
  layout.velocities = cfg.output.velocities;
  layout.double_precision = cfg.output.double_precision;
  layout.config_toml = config_toml;
  layout.observables = observables();
  const std::int64_t first = sim.step();
  H5mdWriter out = new_file ? H5mdWriter::create(opt.output, layout, opt.force)
                            : H5mdWriter::append(opt.output, layout, first - 1);
  if (!ckpt && std::filesystem::exists(ckpt_path)) std::filesystem::remove(ckpt_path);

  signals::install();
  const auto& o = cfg.output;
  const std::int64_t last = cfg.run.steps;
  auto due = [](std::int64_t n, std::int64_t every) { return every > 0 && n % every == 0; };
  Progress progress(first, last, sim.state().size(), !opt.quiet, opt.progress_every);
  int exit_code = 0;
  std::int64_t ckpt_step = ckpt ? first : -1;  // of the checkpoint on disk
  // The state of the last measured step that passed the guard: what a
  // stopped run leaves as its checkpoint.
  Checkpoint good{{}, {}, {}, {}, config_toml, rng_state};
  bool have_good = false;
  std::string fault;
  auto checkpoint = [&](const Checkpoint& c) {
    write_checkpoint(ckpt_path, c);
    ckpt_step = c.state.step;
  };
  try {
    for (;;) {
      const std::int64_t n = sim.step();
      const int sig = signals::pending();
      const bool checkpoint_due = n != first && due(n, o.checkpoint_every);
      if (checkpoint_due || sig != 0 || n == last) {  // never a non-finite checkpoint
        if (auto bad = non_finite_particle(sim.state())) {
          fault = *bad;
          break;
        }
      }
      if (checkpoint_due) checkpoint(snapshot(sim, config_toml, rng_state));
      if (sig != 0) {
        checkpoint(snapshot(sim, config_toml, rng_state));
        progress.finish();
        log::warn("interrupted by signal " + std::to_string(sig) + " at step " + std::to_string(n) +
                  "; checkpoint written, continue with --resume");
        exit_code = 128 + sig;
        break;
      }
      const bool thermo = due(n, o.thermo_every), frame = due(n, o.snapshot_every);
      if (!thermo && !frame && n != last) {
        sim.advance();
        progress.update(n, sim.time());
        continue;
      }
      if (thermo || frame) {
        sim.compute(true);
        if (auto bad = find_fault(sim)) {
          fault = *bad;
          break;
        }
        take_snapshot(good, sim);
        have_good = true;
      }
      const Thermo& t = sim.thermo();
      if (thermo) out.write_observables(n, t.time, row(t));
      if (frame) {
        const auto f = sim.frame_by_id();
        out.write_frame(n, t.time, f[0].data(), f[1].data(), f[2].data(), f[3].data(), f[4].data(), f[5].data(),
                        t.zlo, t.zhi);
      }
      if (n == last) {
        checkpoint(snapshot(sim, config_toml, rng_state));
        break;
      }
      sim.move();
      progress.update(n, sim.time());
    }
    if (!fault.empty()) {
      progress.finish();
      out.close();
      std::string what = "step " + std::to_string(sim.step()) + ": " + fault + "; run stopped";
      if (have_good) {
        checkpoint(good);
        what += ", the checkpoint " + ckpt_path + " holds the last good state (step " +
                std::to_string(good.state.step) + ")";
      } else {
        what += " (no earlier good state to checkpoint)";
      }
      fail(opt.output, what);
    }
    out.close();
  } catch (const Error& e) {
    if (!fault.empty()) throw;
    std::string what = e.what();
    if (ckpt_step >= 0)
      what += "; the checkpoint " + ckpt_path + " of step " + std::to_string(ckpt_step) + " is kept";
    throw Error(what);
  }
  xdmf::refresh_beside(opt.output);  // for ParaView, which reads no H5MD
  progress.finish();
  const double secs = progress.elapsed();
  char buf[256];
  std::snprintf(buf, sizeof buf, "done: %lld steps in %.2f s, %.3g particle-steps/s, %lld neighbour-list builds",
                static_cast<long long>(sim.step() - first), secs, progress.particle_steps_per_second(sim.step()),
                static_cast<long long>(sim.verlet().builds()));
  log::info(buf);
  return exit_code;
}

}  // namespace granvdw
