#include "phase/plug_motion.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "granvdw/error.hpp"

namespace granvdw {

int count_swings(std::span<const double> s, double swing_min) {
  if (s.empty()) return 0;
  int swings = 0, direction = 0;  // +1 rising, -1 falling, 0 not yet known
  double high = s[0], low = s[0];
  for (double v : s) {
    high = std::max(high, v);
    low = std::min(low, v);
    if (direction >= 0 && high - v >= swing_min) {
      if (direction > 0) ++swings;
      direction = -1;
      low = v;
    } else if (direction <= 0 && v - low >= swing_min) {
      if (direction < 0) ++swings;
      direction = 1;
      high = v;
    }
  }
  return swings;
}

void PlugMotion::reset() {
  x_.clear();
  z_.clear();
  concentration_.clear();
}

void PlugMotion::add(const Frame& f, std::span<const std::uint8_t> dense) {
  if (dense.size() != f.size()) fail("plug motion", "dense mask of another frame");
  const double k = 2 * std::numbers::pi / f.box.lx, mid = 0.5 * (f.box.zlo + f.box.zhi);
  double c = 0, s = 0, z = 0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < f.size(); ++i) {
    if (!dense[i]) continue;
    c += std::cos(k * f.x[i]);
    s += std::sin(k * f.x[i]);
    z += f.z[i] - mid;
    ++n;
  }
  if (n == 0) return;
  const double lx = f.box.lx / f.diameter;
  double x = std::atan2(s, c) / k / f.diameter;
  if (!x_.empty()) x += lx * std::round((x_.back() - x) / lx);
  x_.push_back(x);
  z_.push_back(z / static_cast<double>(n) / f.diameter);
  concentration_.push_back(std::hypot(c, s) / static_cast<double>(n));
}

PlugMotionResult PlugMotion::result(double swing_min, int swings_min, double concentration_min) const {
  PlugMotionResult r;
  r.frames = x_.size();
  if (x_.empty()) return r;
  double sum = 0;
  for (double v : concentration_) sum += v;
  r.concentration = sum / static_cast<double>(x_.size());
  const auto axis = [&](const std::vector<double>& v) {
    AxisMotion m;
    const auto [lo, hi] = std::minmax_element(v.begin(), v.end());
    m.amplitude = 0.5 * (*hi - *lo);
    m.swings = count_swings(v, swing_min);
    m.oscillates = m.swings >= swings_min;
    return m;
  };
  if (r.concentration >= concentration_min) r.x = axis(x_);
  r.z = axis(z_);
  return r;
}

}  // namespace granvdw
