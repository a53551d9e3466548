#pragma once
// The slab: periodic in x and y, bounded in z by two walls (lab frame, SI).
#include <cmath>

namespace granvdw {

// Minimum image of one coordinate difference along a periodic edge l (half =
// l / 2); valid for |dx| < 1.5 l, which holds for differences of wrapped
// coordinates. Two selects rather than branches, so that vector lanes can run
// it; the one definition that every pair loop uses.
inline double minimum_image(double dx, double half, double l) {
  const double below = dx < -half ? -l : 0.0;
  return dx - (dx > half ? l : below);
}

struct Box {
  double lx = 0, ly = 0;    // periodic edges
  double zlo = 0, zhi = 0;  // wall planes at this instant

  double lz() const { return zhi - zlo; }
  double volume() const { return lx * ly * lz(); }

  // Minimum image in the periodic directions (granvdw::minimum_image).
  void minimum_image(double& dx, double& dy) const {
    dx = granvdw::minimum_image(dx, 0.5 * lx, lx);
    dy = granvdw::minimum_image(dy, 0.5 * ly, ly);
  }
  static double wrap(double x, double l) {
    x = std::fmod(x, l);
    return x < 0 ? x + l : x;
  }
};

}  // namespace granvdw
