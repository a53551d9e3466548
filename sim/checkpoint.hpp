#pragma once
// Exact restart state in a small HDF5 file beside the trajectory (RUN.h5 ->
// RUN.h5.ckpt): float64 state, the Verlet list's reference positions, the
// resolved configuration and the generator state. Written to a temporary
// file and renamed, so a crash never leaves a half-written checkpoint.
#include <string>
#include <vector>

#include "state.hpp"

namespace granvdw {

struct Checkpoint {
  State state;
  std::vector<double> ref_x, ref_y, ref_z;
  std::string config_toml;
  std::string rng_state;
};

std::string checkpoint_path(const std::string& trajectory);
void write_checkpoint(const std::string& path, const Checkpoint& c);
Checkpoint read_checkpoint(const std::string& path);

}  // namespace granvdw
