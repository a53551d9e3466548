// granvdw-analyze observables: per-frame series and distributions averaged
// over the selected frames, to HDF5 (and CSV tables, and a JSON summary).
#include <cstdio>
#include <memory>
#include <optional>
#include <string>

#include "commands.hpp"
#include "granvdw/output_file.hpp"
#include "observables_output.hpp"
#include "options.hpp"
#include "trajectory_input.hpp"
#include "trajectory_observables.hpp"

namespace granvdw {
namespace {

struct ObservablesOptions {
  InputOptions input;
  ObservableSettings settings;
  std::string output, csv_dir;
  bool json = false;
};

void run_observables(const ObservablesOptions& o) {
  const TrajectoryInput input(o.input);
  io::refuse_input_as_output(o.output);  // now, not after the analysis
  std::optional<TrajectoryObservables> obs;
  input.analyse([&](std::size_t index, const Frame& frame, const FrameAnalysis& analysis) {
    if (!obs) obs.emplace(o.settings, frame);
    obs->add(index, frame, analysis);
  });
  write_observables_hdf5(o.output, input, *obs);
  if (!o.csv_dir.empty()) write_observables_csv(o.csv_dir, *obs);
  if (o.json) io::write_stdout(observables_json(input, *obs));
}

}  // namespace

void add_observables_command(CLI::App& app) {
  auto o = std::make_shared<ObservablesOptions>();
  CLI::App* cmd = add_trajectory_command(app, "observables",
                                         "per-frame series, distributions of phi_loc, q6, Z, xi, g(r) and density "
                                         "profiles over the selected frames (HDF5; CSV and JSON on request)",
                                         o->input, o->output, "HDF5 file to write");
  cmd->add_option("--csv", o->csv_dir, "also write plain CSV tables into this directory");
  cmd->add_flag("--json", o->json, "print a JSON summary on stdout");
  ObservableSettings& s = o->settings;
  add_positive_option(*cmd, "--bins", s.bins, "bins of the phi_loc and q6 distributions over [0, 1)");
  add_positive_option(*cmd, "--rdf-max", s.rdf_max, "g(r) range in diameters (clipped to fit the box)");
  add_positive_option(*cmd, "--rdf-bins", s.rdf_bins, "g(r) bins");
  add_positive_option(*cmd, "--x-bin", s.x_bin, "x profile bin width in diameters");
  add_positive_option(*cmd, "--z-bin", s.z_bin, "z profile bin width in diameters");
  cmd->callback([o] { run_observables(*o); });
}

}  // namespace granvdw
