#pragma once
// One snapshot as every analysis sees it: SI positions (x, y wrapped into the
// periodic box), the slab with its wall planes, and the particle diameter.
#include <cstdint>
#include <vector>

#include "granvdw/box.hpp"

namespace granvdw {

struct Frame {
  Box box;
  std::vector<double> x, y, z;
  double diameter = 0;
  std::int64_t step = 0;
  double time = 0;

  std::size_t size() const { return x.size(); }
};

}  // namespace granvdw

namespace granvdw {
class TrajectoryReader;
// Frame `index` of a trajectory, with the diameter to use for it.
Frame load_frame(const TrajectoryReader& reader, std::size_t index, double diameter);
}  // namespace granvdw
