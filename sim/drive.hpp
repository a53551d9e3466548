#pragma once
// The two walls move together: z_b(t) = A sin(omega t), z_t = z_b + L.
#include <cmath>

namespace granvdw {

struct Drive {
  double amplitude = 0, omega = 0, gap = 0;

  double bottom(double t) const { return amplitude * std::sin(omega * t); }
  double top(double t) const { return bottom(t) + gap; }
  double velocity(double t) const { return amplitude * omega * std::cos(omega * t); }
};

}  // namespace granvdw
