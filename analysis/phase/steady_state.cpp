#include "phase/steady_state.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "granvdw/error.hpp"

namespace granvdw {
namespace {

double mean_of(std::span<const double> x, std::size_t lo, std::size_t hi) {
  double s = 0;
  for (std::size_t i = lo; i < hi; ++i) s += x[i];
  return s / static_cast<double>(hi - lo);
}

double squares_about(std::span<const double> x, std::size_t lo, std::size_t hi, double m) {
  double s = 0;
  for (std::size_t i = lo; i < hi; ++i) s += (x[i] - m) * (x[i] - m);
  return s;
}

}  // namespace

SteadyState::SteadyState(std::size_t samples_per_cycle, double tolerance)
    : samples_per_cycle_(samples_per_cycle), tolerance_(tolerance) {
  if (samples_per_cycle == 0) fail("steady state", "a drive cycle must hold at least one sample");
  if (!(tolerance >= 0)) fail("steady state", "the drift tolerance must not be negative");
}

void SteadyState::compute(std::span<const std::int64_t> step, std::span<const double> value) {
  if (step.size() != value.size()) fail("steady state", "steps and values differ in length");
  for (double v : value)
    if (!std::isfinite(v)) fail("steady state", "the energy series holds a non-finite value");
  const std::size_t n = value.size();
  steady_ = false;
  truncated_ = 0;
  batch_ = std::max<std::size_t>(1, std::min(samples_per_cycle_, n / 20));
  batches_ = n / batch_;
  start_step_ = n ? step.back() : 0;
  steady_mean_ = drift_ = 0;
  if (too_short()) return;

  // Batches end at the series' end, so the leftover samples fall at the
  // start, inside the transient.
  const std::size_t skip = n - batches_ * batch_;
  std::vector<double> mean(batches_);
  for (std::size_t b = 0; b < batches_; ++b)
    mean[b] = mean_of(value, skip + b * batch_, skip + (b + 1) * batch_);

  // Suffix sums of the batch means, centred on the last one so that large
  // offsets (a potential energy of -1e-11 J varying in the 1e-15) keep their
  // precision.
  const double ref = mean.back();
  std::vector<double> s1(batches_ + 1, 0.0), s2(batches_ + 1, 0.0);
  for (std::size_t b = batches_; b-- > 0;) {
    const double x = mean[b] - ref;
    s1[b] = s1[b + 1] + x;
    s2[b] = s2[b + 1] + x * x;
  }
  std::size_t best = 0;
  double best_value = INFINITY;
  for (std::size_t d = 0; 2 * d <= batches_; ++d) {
    const double m = static_cast<double>(batches_ - d);
    const double mser = std::max(0.0, s2[d] - s1[d] * s1[d] / m) / (m * m);
    if (mser < best_value) {
      best_value = mser;
      best = d;
    }
  }
  truncated_ = best;
  start_step_ = step[skip + best * batch_];

  const std::size_t h = (batches_ - best) / 2;  // >= 2 since batches_ >= 10
  const std::size_t a0 = best, b0 = batches_ - h;
  const double ma = mean_of(mean, a0, a0 + h), mb = mean_of(mean, b0, batches_);
  const double pooled = (squares_about(mean, a0, a0 + h, ma) + squares_about(mean, b0, batches_, mb)) /
                        static_cast<double>(2 * h - 2);
  const double se = std::sqrt(pooled * 2.0 / static_cast<double>(h));
  steady_mean_ = mean_of(mean, best, batches_);
  drift_ = mb - ma;
  steady_ = !(std::fabs(drift_) > 3 * se && std::fabs(drift_) > tolerance_ * std::fabs(steady_mean_));
}

}  // namespace granvdw
