#pragma once
// The runtime guard: a run whose state has left the model (non-finite values,
// overlaps no physical state reaches) stops instead of writing nonsense. It
// looks only at steps that are measured anyway (thermo and frames), so it
// costs an O(N) pass there and nothing on the other steps.
#include <optional>
#include <string>

#include "simulation.hpp"

namespace granvdw {

// What is wrong and with which particle (original id), for the message.
std::optional<std::string> non_finite_particle(const State& s);
// After compute(true): non-finite state, or thermo().max_overlap beyond
// kMaxOverlap (then the worst pair or wall contact is named).
std::optional<std::string> find_fault(const Simulation& sim);

}  // namespace granvdw
