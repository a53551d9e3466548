#pragma once
// A whole run as the command line sees it: start or resume, the output
// cadence, checkpoints, signals and progress.
#include <string>
#include <vector>

namespace granvdw {

struct RunOptions {
  std::string config_path;
  std::vector<std::string> overrides;
  std::string output;
  int threads = 0;  // 0: OpenMP default
  bool resume = false, force = false, quiet = false, dry_run = false;
  double progress_every = 600;  // s between progress lines when stderr is no terminal; 0: none
};

// Returns the process exit code: 0 done, 128 + signal when interrupted
// (after writing a checkpoint). Throws granvdw::Error on bad input.
int run(const RunOptions& opt);

}  // namespace granvdw
