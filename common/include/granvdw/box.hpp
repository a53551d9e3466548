#pragma once
// The slab: periodic in x and y, bounded in z by two walls (lab frame, SI).
#include <cmath>

namespace granvdw {

struct Box {
  double lx = 0, ly = 0;    // periodic edges
  double zlo = 0, zhi = 0;  // wall planes at this instant

  double lz() const { return zhi - zlo; }
  double volume() const { return lx * ly * lz(); }

  // Minimum image in the periodic directions; valid for |d| < 1.5 L, which
  // holds for differences of wrapped coordinates.
  void minimum_image(double& dx, double& dy) const {
    if (dx > 0.5 * lx) dx -= lx; else if (dx < -0.5 * lx) dx += lx;
    if (dy > 0.5 * ly) dy -= ly; else if (dy < -0.5 * ly) dy += ly;
  }
  static double wrap(double x, double l) {
    x = std::fmod(x, l);
    return x < 0 ? x + l : x;
  }
};

}  // namespace granvdw
