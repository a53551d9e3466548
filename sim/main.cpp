// granvdw-sim: soft-sphere MD of a vibrated cohesive granular gas.
#include <CLI/CLI.hpp>
#include <cstdio>

#include "granvdw/error.hpp"
#include "granvdw/thread_limit.hpp"
#include "granvdw/usage.hpp"
#include "granvdw/version.hpp"
#include "run.hpp"

int main(int argc, char** argv) {
  granvdw::cap_environment_threads();
  CLI::App app{"granvdw-sim: vibrated granular gas with van der Waals cohesion (soft-sphere MD, H5MD output)"};
  granvdw::RunOptions opt;
  app.add_option("config", opt.config_path, "TOML configuration (see data/thesis.toml)")->required();
  app.add_option("-o,--output", opt.output, "trajectory to write (H5MD); checkpoint goes to OUTPUT.ckpt")
      ->required()
      ->check(granvdw::usage::non_empty());
  app.add_option("--set", opt.overrides, "override a key: section.key=value (repeatable)");
  app.add_option("--threads", opt.threads, "OpenMP threads (default: all cores)")
      ->check(granvdw::usage::thread_count());
  app.add_flag("--resume", opt.resume, "continue OUTPUT from its checkpoint (run.steps may be raised)");
  app.add_flag("--force", opt.force, "overwrite an existing OUTPUT");
  app.add_flag("-q,--quiet", opt.quiet, "no start-up report and no progress line");
  app.add_option("--progress-every", opt.progress_every,
                 "seconds between progress lines when stderr is no terminal (a log, a SLURM job); 0: none")
      ->capture_default_str()
      ->check(granvdw::usage::non_negative());
  app.add_flag("--dry-run", opt.dry_run, "validate the configuration, print derived quantities, write nothing");
  app.set_version_flag("--version", std::string("granvdw-sim ") + granvdw::kVersion);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return granvdw::usage::exit_for(app, e, "granvdw-sim");
  }
  if (opt.resume && opt.force) {
    std::fprintf(stderr, "error: --resume and --force exclude each other\n");
    return granvdw::usage::kExitStatus;
  }
  try {
    return granvdw::run(opt);
  } catch (const granvdw::Error& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
}
