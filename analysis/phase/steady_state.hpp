#pragma once
// When an energy time series stopped drifting, and whether it did.
//
// The series is first averaged in batches of one drive cycle, so that the
// oscillation the walls impose on the energy does not read as drift (fewer
// than 20 cycles: batches of n/20 samples). The start of the steady part is
// the truncation point of the marginal standard error rule (MSER, White
// 1997), the standard cut of an initial transient: the number of leading
// batches d <= n/2 that minimises sum_{i>=d} (x_i - mean_d)^2 / (n - d)^2
// (K. P. White, Simulation 69, 323 (1997), doi:10.1177/003754979706900601).
// MSER alone does not notice a steady drift (a slope that spreads the tail
// evenly), so the verdict comes from the steady part itself: it is still
// drifting when the means of its two halves differ by more than three
// standard errors (batch means taken as independent) and by more than
// `tolerance` of its mean. Simulated white noise of 20 to 200 batches gives
// that verdict in under 0.5% of series; a drift of 4 noise widths over 50
// batches is caught in 70%, over 200 batches always.
#include <cstddef>
#include <cstdint>
#include <span>

namespace granvdw {

class SteadyState {
 public:
  // Fewer batches than this leave nothing to decide: the series counts as
  // not steady.
  static constexpr std::size_t kMinBatches = 10;

  // samples_per_cycle: how many samples one drive cycle holds (>= 1).
  explicit SteadyState(std::size_t samples_per_cycle, double tolerance = 0.01);

  // step[i] and value[i] are one sample; steps increase.
  void compute(std::span<const std::int64_t> step, std::span<const double> value);

  bool steady() const { return steady_; }
  bool too_short() const { return batches_ < kMinBatches; }
  // First step of the steady part (the truncation point); the last step when
  // the series is too short to tell.
  std::int64_t start_step() const { return start_step_; }
  std::size_t batch_size() const { return batch_; }
  std::size_t batches() const { return batches_; }
  std::size_t truncated_batches() const { return truncated_; }
  // Mean of the steady part, and its change from the first half of the
  // steady part to the second (what "still drifting" refers to).
  double steady_mean() const { return steady_mean_; }
  double drift() const { return drift_; }

 private:
  std::size_t samples_per_cycle_;
  double tolerance_;
  bool steady_ = false;
  std::int64_t start_step_ = 0;
  std::size_t batch_ = 1, batches_ = 0, truncated_ = 0;
  double steady_mean_ = 0, drift_ = 0;
};

}  // namespace granvdw
