#pragma once
// The options every granvdw-analyze command shares: the trajectory, the frame
// selection and the per-frame analysis settings (physics.md section 5).
#include <CLI/CLI.hpp>
#include <string>

#include "pipeline.hpp"

namespace granvdw {

struct InputOptions {
  std::string path;
  std::string frames = "-1";
  std::string diameter;  // empty: from the file's /parameters
  AnalysisSettings settings;
  int threads = 0;  // 0: OpenMP's default
  bool quiet = false;
};

// Adds the positional RUN.h5 and --frames, --diameter, --rc, --dc, --xi-min,
// --threads, -q/--quiet to `command`, storing into `options`.
void add_input_options(CLI::App& command, InputOptions& options);

// A length as given to --diameter: metres, or a number with an H5MD unit
// ("70um", "0.07 mm"); throws granvdw::Error for anything else.
double parse_length(const std::string& text, const std::string& where);

}  // namespace granvdw
