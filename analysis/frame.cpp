#include "frame.hpp"

#include "granvdw/trajectory_reader.hpp"

namespace granvdw {

Frame load_frame(const TrajectoryReader& reader, std::size_t index, double diameter) {
  Frame f;
  reader.positions(index, f.x, f.y, f.z);
  f.box = reader.box(index);
  f.diameter = diameter;
  f.step = reader.step(index);
  f.time = reader.time(index);
  return f;
}

}  // namespace granvdw
