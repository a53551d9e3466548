#pragma once
// Exact restart state in a small HDF5 file beside the trajectory (RUN.h5 ->
// RUN.h5.ckpt): float64 state, the Verlet list's reference positions, the
// resolved configuration and the generator state. Built in memory, written
// to a temporary file, synced and renamed: a crash or a full disk never
// leaves a half-written checkpoint, and the previous one stays.
#include <cstdint>
#include <string>
#include <vector>

#include "granvdw/params.hpp"
#include "state.hpp"

namespace granvdw {

struct Checkpoint {
  State state;
  std::vector<double> ref_x, ref_y, ref_z;
  std::string config_toml;
  std::string rng_state;
};

// Deepest a wall or a partner may press into a particle in any state the
// model reaches (docs/model.md: k = 0.5 N/m; the driven gas stays far below).
// Beyond it the soft-sphere model is meaningless: the time step or the
// speeds are wrong. Shared by the checkpoint check and the runtime guard.
inline constexpr double kMaxOverlap = 0.25;  // d

std::string checkpoint_path(const std::string& trajectory);
// Throws "path: reason" (with the system's reason, e.g. a full disk).
void write_checkpoint(const std::string& path, const Checkpoint& c);
// Reads and checks the structure: every dataset present, all of one length.
Checkpoint read_checkpoint(const std::string& path);
// The state itself: ids a permutation of 0..N-1, every value finite, x and y
// in the box, every centre within kMaxOverlap of the walls at its step, and
// 0 <= step <= last_step. Throws "path: what is wrong" at the first fault.
void validate_checkpoint(const std::string& path, const Checkpoint& c, const Params& p, std::int64_t last_step);

}  // namespace granvdw
