// What granvdw-sim says a run will cost (sim/cost.hpp), against counts made
// by hand for the thesis point.
#include "cost.hpp"

#include <gtest/gtest.h>

#include "granvdw/config.hpp"

namespace granvdw {
namespace {

TEST(RunCost, ThesisPointAsTheThesisRanIt) {
  const Config c = parse_config("[run]\nsteps = 100_000_000\n", "t");  // frames every 5000, thermo every 1000
  const RunCost r = run_cost(c, 18090, 0, 2);
  EXPECT_EQ(r.frames, 20001);  // steps 0, 5000, ..., 1e8
  EXPECT_EQ(r.thermo_rows, 100001);
  // float32 positions and velocities: 18090 x 3 x 4 x 2 B a frame, 16 B of walls.
  const double frames = 20001.0 * (18090 * 24 + 16), thermo = 100001.0 * 11 * 24, ckpt = 18090.0 * 17 * 8;
  EXPECT_DOUBLE_EQ(r.bytes, frames + thermo + ckpt);
  EXPECT_NEAR(r.bytes / 1e9, 8.7, 0.05);
  EXPECT_DOUBLE_EQ(r.seconds_gas, 18090 * 1e8 / 1.36e8);
  EXPECT_DOUBLE_EQ(r.seconds_plug, 18090 * 1e8 / 5.8e7);
  EXPECT_DOUBLE_EQ(run_cost(c, 18090, 0, 1).seconds_gas, 2 * r.seconds_gas);
  EXPECT_DOUBLE_EQ(run_cost(c, 18090, 0, 16).seconds_gas, r.seconds_gas);  // 2 cores measured, no more promised
}

TEST(RunCost, AResumedRunCountsWhatIsLeft) {
  const Config c = parse_config(
      "[run]\nsteps = 1_000_000\n[output]\nsnapshot_every = 50_000\nthermo_every = 10_000\nvelocities = false\n"
      "double_precision = true\n",
      "t");
  const RunCost r = run_cost(c, 1000, 500'001, 2);
  EXPECT_EQ(r.frames, 10);  // 550000 ... 1000000
  EXPECT_EQ(r.thermo_rows, 50);
  EXPECT_DOUBLE_EQ(r.bytes, 10.0 * (1000 * 24 + 16) + 50.0 * 11 * 24 + 1000.0 * 17 * 8);
  EXPECT_DOUBLE_EQ(r.seconds_gas, 1000 * 499'999 / 1.36e8);
  EXPECT_EQ(run_cost(c, 1000, 1'000'000, 2).frames, 1);
}

}  // namespace
}  // namespace granvdw
