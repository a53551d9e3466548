// granvdw-analyze: the observables of docs/model.md section 5 from any H5MD
// trajectory (docs/analysis.md).
#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>
#include <string>

#include "commands.hpp"
#include "granvdw/error.hpp"
#include "granvdw/output_file.hpp"
#include "granvdw/thread_limit.hpp"
#include "granvdw/usage.hpp"
#include "granvdw/version.hpp"

int main(int argc, char** argv) {
  CLI::App app{"granvdw-analyze: structure and phase observables of a granular trajectory (H5MD)"};
  app.set_version_flag("--version", std::string("granvdw-analyze ") + granvdw::kVersion);
  app.require_subcommand(1);
  granvdw::add_particles_command(app);
  granvdw::add_observables_command(app);
  granvdw::add_xyz_command(app);
  granvdw::add_xdmf_command(app);
  granvdw::add_classify_command(app);
  granvdw::add_table_command(app);
  granvdw::add_predict_command(app);
  granvdw::cap_environment_threads();
  // A command's files appear together when it succeeds, or not at all.
  granvdw::io::install_signal_cleanup();
  granvdw::io::Transaction outputs;
  try {
    app.parse(argc, argv);
    granvdw::io::check_stdout();
    outputs.commit();
  } catch (const CLI::ParseError& e) {
    return granvdw::usage::exit_for(app, e, "granvdw-analyze");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
  return 0;
}
