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
#include "granvdw/xdmf_writer.hpp"
#include "init.hpp"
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

}  // namespace

int run(const RunOptions& opt) {
  log::set_quiet(opt.quiet);
  Config cfg = load_config(opt.config_path, opt.overrides);
  if (opt.threads > 0) omp_set_num_threads(opt.threads);
  if (opt.output.empty()) fail("-o", "an output trajectory is required");
  const std::string ckpt_path = checkpoint_path(opt.output);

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
    if (!bad.empty()) {
      std::string list;
      for (auto& k : bad) list += (list.empty() ? "" : ", ") + k;
      fail(opt.config_path, "differs from the checkpointed run in " + list +
                                " (only run.steps and output.* may change on --resume)");
    }
    const Config requested = cfg;
    cfg = saved;
    cfg.run.steps = requested.run.steps;
    cfg.output = requested.output;
    if (ckpt->state.step > cfg.run.steps)
      fail("run.steps", "the checkpoint is at step " + std::to_string(ckpt->state.step) + ", beyond run.steps");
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
  layout.lx = p.lx;
  layout.ly = p.ly;
  layout.lz = p.L;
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
  Progress progress(first, last, sim.state().size(), !opt.quiet);
  int exit_code = 0;
  for (;;) {
    const std::int64_t n = sim.step();
    if (n != first && due(n, o.checkpoint_every)) write_checkpoint(ckpt_path, snapshot(sim, config_toml, rng_state));
    if (const int sig = signals::pending()) {
      write_checkpoint(ckpt_path, snapshot(sim, config_toml, rng_state));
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
    if (thermo || frame) sim.compute(true);
    const Thermo& t = sim.thermo();
    if (thermo) out.write_observables(n, t.time, row(t));
    if (frame) {
      const auto f = sim.frame_by_id();
      out.write_frame(n, t.time, f[0].data(), f[1].data(), f[2].data(), f[3].data(), f[4].data(), f[5].data(),
                      t.zlo, t.zhi);
    }
    if (n == last) {
      write_checkpoint(ckpt_path, snapshot(sim, config_toml, rng_state));
      break;
    }
    sim.move();
    progress.update(n, sim.time());
  }
  out.flush();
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
