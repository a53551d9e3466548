#pragma once
// The options every granvdw-analyze command shares: the trajectory, the frame
// selection and the per-frame analysis settings (docs/model.md section 5).
#include <CLI/CLI.hpp>
#include <array>
#include <string>

#include "granvdw/usage.hpp"
#include "pipeline.hpp"

namespace granvdw {

struct InputOptions {
  std::string path;
  std::string frames = "-1";
  std::string diameter;  // empty: from the file's /parameters
  std::string group;        // H5MD particles group; empty: the only one
  std::string walls;        // "ZLO,ZHI" in the file's length unit; empty: from the file
  std::string length_unit;  // a LAMMPS dump's; empty: its ITEM: UNITS, else reduced
  AnalysisSettings settings;
  int threads = 0;  // 0: OpenMP's default
  bool quiet = false;
};

// Adds the positional RUN.h5 and --frames, --diameter, --group, --walls,
// --length-unit, --rc, --dc, --xi-min, --threads, -q/--quiet to `command`,
// storing into `options`.
void add_input_options(CLI::App& command, InputOptions& options);

// A subcommand of `app` that reads a trajectory (add_input_options) and
// writes the required -o/--output file.
CLI::App* add_trajectory_command(CLI::App& app, const std::string& name, const std::string& description,
                                 InputOptions& input, std::string& output, const std::string& output_help);

// A numeric option that must be positive, its default shown in --help.
template <class T>
CLI::Option* add_positive_option(CLI::App& command, const std::string& name, T& value, const std::string& help) {
  return command.add_option(name, value, help)->capture_default_str()->check(usage::positive());
}

// A length as given to --diameter: metres, or a number with an H5MD unit
// ("70um", "0.07 mm"); throws granvdw::Error for anything else.
double parse_length(const std::string& text, const std::string& where);

// "ZLO,ZHI" as --walls takes it: two numbers, ZLO < ZHI; throws granvdw::Error.
std::array<double, 2> parse_walls(const std::string& text, const std::string& where);

}  // namespace granvdw
