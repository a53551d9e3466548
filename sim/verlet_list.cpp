#include "verlet_list.hpp"
#include "granvdw/parallel.hpp"

#include <algorithm>

namespace granvdw {

void VerletList::build(const State& s, const Box& box) { build_from(s.x, s.y, s.z, box); }

void VerletList::build_from(std::vector<double> x, std::vector<double> y, std::vector<double> z,
                            const Box& box) {
  rx_ = std::move(x);
  ry_ = std::move(y);
  rz_ = std::move(z);
  build_neighbor_list(rx_, ry_, rz_, box, r_cut_ + skin_, list_);
  ++builds_;
}

bool VerletList::update(const State& s, const Box& box) {
  const std::size_t n = s.size();
  if (rx_.size() != n) {
    build(s, box);
    return true;
  }
  const double limit2 = 0.25 * skin_ * skin_;
  bool moved = false;
#pragma omp parallel for schedule(static) reduction(|| : moved) if (n >= kMinParallel)
  for (std::size_t i = 0; i < n; ++i) {
    double dx = s.x[i] - rx_[i], dy = s.y[i] - ry_[i];
    const double dz = s.z[i] - rz_[i];
    box.minimum_image(dx, dy);
    moved = moved || dx * dx + dy * dy + dz * dz > limit2;
  }
  if (moved) build(s, box);
  return moved;
}

}  // namespace granvdw
