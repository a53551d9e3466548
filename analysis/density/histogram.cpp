#include "density/histogram.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "granvdw/error.hpp"

namespace granvdw {

std::uint64_t BinCounts::in_range() const {
  return std::accumulate(bins.begin(), bins.end(), std::uint64_t{0});
}

Histogram::Histogram(double lo, double hi, std::size_t nbins)
    : lo_(lo), hi_(hi), width_((hi - lo) / static_cast<double>(nbins)) {
  if (!(std::isfinite(lo) && std::isfinite(hi) && lo < hi))
    fail("histogram", "the range needs finite lo < hi");
  if (nbins == 0) fail("histogram", "the number of bins must be positive");
  frame_.bins.assign(nbins, 0);
  total_.bins.assign(nbins, 0);
}

void Histogram::add(double value) {
  if (std::isnan(value)) fail("histogram", "value is not a number");
  // The last bin is closed: hi itself, and what rounding puts a hair past it
  // (q6 = 1 of a particle with one neighbour), belong to it.
  if (value < lo_) {
    ++frame_.underflow;
  } else if (value > hi_ + 1e-12 * (hi_ - lo_)) {
    ++frame_.overflow;
  } else {
    const auto b = static_cast<std::size_t>((value - lo_) / width_);
    ++frame_.bins[std::min(b, nbins() - 1)];
  }
}

void Histogram::add(std::span<const double> values) {
  for (double v : values) add(v);
}

void Histogram::end_frame() {
  for (std::size_t b = 0; b < nbins(); ++b) total_.bins[b] += frame_.bins[b];
  total_.underflow += frame_.underflow;
  total_.overflow += frame_.overflow;
  frame_ = BinCounts{std::vector<std::uint64_t>(nbins(), 0)};
  ++frames_;
}

void Histogram::reset() {
  frame_ = BinCounts{std::vector<std::uint64_t>(nbins(), 0)};
  total_ = frame_;
  frames_ = 0;
}

std::vector<double> Histogram::centers() const {
  std::vector<double> c(nbins());
  for (std::size_t b = 0; b < c.size(); ++b) c[b] = lo_ + (static_cast<double>(b) + 0.5) * width_;
  return c;
}

std::vector<double> Histogram::density() const {
  std::vector<double> p(nbins(), 0.0);
  const std::uint64_t n = total_.in_range();
  if (n == 0) return p;
  const double norm = 1.0 / (static_cast<double>(n) * width_);
  for (std::size_t b = 0; b < p.size(); ++b) p[b] = static_cast<double>(total_.bins[b]) * norm;
  return p;
}

std::optional<double> Histogram::highest_peak(double lo, double hi) const {
  if (!(lo <= hi)) fail("histogram peak", "the sub-range needs lo <= hi");
  const auto& c = total_.bins;
  const double first = std::ceil((lo - lo_) / width_ - 0.5);  // lowest b with centre >= lo
  const double last = std::floor((hi - lo_) / width_ - 0.5);  // highest b with centre <= hi
  const double top = static_cast<double>(nbins() - 1);
  if (first > top || last < 0 || first > last) return std::nullopt;
  const auto b0 = static_cast<std::size_t>(std::max(first, 0.0));
  const auto b1 = static_cast<std::size_t>(std::min(last, top));

  std::size_t m = b0;
  for (std::size_t b = b0 + 1; b <= b1; ++b)
    if (c[b] > c[m]) m = b;
  if (c[m] == 0) return std::nullopt;
  // A maximum on the sub-range's edge that the distribution outside it
  // exceeds is the flank of a peak elsewhere (a gas's tail at phi_loc 0.3),
  // not a peak of the sub-range.
  if ((m == b0 && b0 > 0 && c[b0 - 1] >= c[m]) || (m == b1 && b1 + 1 < nbins() && c[b1 + 1] >= c[m]))
    return std::nullopt;

  const double centre = lo_ + (static_cast<double>(m) + 0.5) * width_;
  if (m == 0 || m + 1 == nbins() || c[m - 1] > c[m] || c[m + 1] > c[m]) return centre;
  const double left = static_cast<double>(c[m - 1]), mid = static_cast<double>(c[m]),
               right = static_cast<double>(c[m + 1]);
  const double curvature = left - 2 * mid + right;
  if (curvature == 0) return centre;  // a flat top of three equal bins
  return centre + 0.5 * (left - right) / curvature * width_;
}

}  // namespace granvdw
