#pragma once
// Frames that are independent samples of a steady state (thesis 4.2.1:
// "averaging over 20 independent, steady-state snapshots"): consecutive
// quarter-cycle frames of a plug are not, the plug's structure and place
// change over 1e6 steps and more.
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace granvdw {

// Indices (ascending) of at most `count` frames among steps[first..], each
// at least `spacing` steps after the one before, ending with the last frame:
// picked from the end, each the latest frame `spacing` or more before the
// previous pick (which yields the most frames). `steps` increases.
std::vector<std::size_t> spaced_frames(std::span<const std::int64_t> steps, std::size_t first,
                                       std::int64_t spacing, std::size_t count);

}  // namespace granvdw
