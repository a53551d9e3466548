#pragma once
// What a run will cost, said before it starts (the start-up lines and
// --dry-run): frames, bytes on disk and the time at the measured rates.
//
//   bytes  = frames (N 3 w (1 + v) + 16) + thermo rows (11 series x 24 B)
//            + checkpoint (N 17 x 8 B),   w = 4 or 8 B, v = velocities stored
//   time   = N (steps - step0) / rate,   rate from docs/performance.md's
//            current figures on the thesis box, 2 threads: a homogeneous gas
//            and a dense crystal plug beside its gas, the two ends a thesis
//            point spends its steps between; scaled by threads / 2.
#include <cstdint>
#include <string>

#include "granvdw/config.hpp"

namespace granvdw {

struct RunCost {
  std::int64_t frames = 0, thermo_rows = 0;
  double bytes = 0;                          // trajectory and checkpoint
  double seconds_gas = 0, seconds_plug = 0;  // wall-clock, at the measured rates
};

RunCost run_cost(const Config& c, std::int64_t particles, std::int64_t first_step, int threads);

// "output = ... frames, ... GB; time = ... h (gas) to ... h (plug) ..." lines.
std::string describe(const RunCost& cost, int threads);

}  // namespace granvdw
