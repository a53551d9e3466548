#pragma once
// Where the plug is from frame to frame (thesis 3.4.3, fig. 3.8: "the solid
// plug oscillates up and down between two walls ... it needs to be
// monitored otherwise statistical averages may show spurious effects").
//
// Per frame, the dense part's centre:
// - along x, the circular mean of x (periodic): the angle of
//   sum_i exp(2 pi i x_i / lx), unwrapped across frames (each frame's centre
//   taken within lx/2 of the previous one); `concentration` is the length
//   of that mean vector over n (1: a point, 0: spread evenly along x);
// - along z, the mean height above the mid-plane of the walls.
// A swing is a retreat of at least `swing_min` from the running extreme of
// the series (smaller wobbles are not counted); the plug oscillates along
// an axis with `swings_min` or more swings. The amplitude is half the range
// of the centre over the frames. The x motion is left at zero when the
// mean concentration is below `concentration_min` (a dense part spread
// along x, a spanning cluster or a homogeneous state, has no centre in x).
// Frames without a dense particle are skipped.
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "frame.hpp"

namespace granvdw {

struct AxisMotion {
  double amplitude = 0;  // half the range of the centre, diameters
  int swings = 0;
  bool oscillates = false;
};

struct PlugMotionResult {
  std::size_t frames = 0;      // with a dense part
  double concentration = 0;    // mean over those frames
  AxisMotion x, z;
};

class PlugMotion {
 public:
  void add(const Frame& frame, std::span<const std::uint8_t> dense);
  void reset();

  // Centres per frame with a dense part, in diameters (x unwrapped).
  const std::vector<double>& x_centre() const { return x_; }
  const std::vector<double>& z_centre() const { return z_; }
  PlugMotionResult result(double swing_min, int swings_min, double concentration_min) const;

 private:
  std::vector<double> x_, z_, concentration_;
};

// Swings of a series: retreats of at least `swing_min` from its running extreme.
int count_swings(std::span<const double> series, double swing_min);

}  // namespace granvdw
