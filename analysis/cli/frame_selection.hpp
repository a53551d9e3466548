#pragma once
// --frames: a Python index or slice over the frames of a trajectory,
// "5", "-1" (the last), "-20:" (the last 20), "0:100:10", "::-1", ":" (all),
// with Python's rules for negative and out-of-range bounds. A single index
// must exist; a slice may select nothing, which is an error here since there
// would be nothing to analyse.
#include <cstddef>
#include <string_view>
#include <vector>

namespace granvdw {

// File frame indices in selection order; throws granvdw::Error naming the
// spec for a malformed one, a missing index or an empty selection.
std::vector<std::size_t> select_frames(std::string_view spec, std::size_t n_frames);

}  // namespace granvdw
