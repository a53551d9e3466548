#pragma once
#include <cstddef>

namespace granvdw {

// Below this many particles a parallel region costs more than it saves
// (fork/join is microseconds, far more when cores are oversubscribed), so
// loops run serially. Results are identical either way: every parallel loop
// writes per-particle outputs only.
inline constexpr std::size_t kMinParallel = 2048;

// Particles per scheduling chunk: small enough to interleave a dense plug
// (whose particles may be contiguous in index, e.g. a crystal start) over all
// threads, large enough to keep each thread's memory accesses contiguous.
inline constexpr int kChunk = 256;

}  // namespace granvdw
