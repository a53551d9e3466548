#pragma once
// Exact dynamical state of a run (structure of arrays, SI). Everything a
// checkpoint must hold to continue bit for bit lives here.
#include <array>
#include <cstdint>
#include <vector>

namespace granvdw {

struct State {
  std::vector<double> x, y, z;       // r^n, x and y wrapped into the box
  std::vector<double> vx, vy, vz;    // v^{n-1/2}
  std::vector<double> ax, ay, az;    // F^{n-1}/m, for the predicted dashpot velocity
  // Per-particle running sums (a fixed summation order whatever the thread
  // count): energy dissipated by dashpots and work done on it by the walls.
  std::vector<double> dissipated, wall_work;
  // Particles are kept in cell order for memory locality; id[k] is the
  // original index of the particle stored at k (outputs are in id order).
  std::vector<std::uint32_t> id;
  std::int64_t step = 0;

  std::size_t size() const { return x.size(); }
  void resize(std::size_t n) {
    for (auto* v : fields()) v->assign(n, 0.0);
    id.resize(n);
    for (std::size_t i = 0; i < n; ++i) id[i] = static_cast<std::uint32_t>(i);
  }
  // Particle k becomes the particle that was at order[k], in every field.
  void reorder(const std::vector<std::uint32_t>& order);
  // Every per-particle floating-point field, for permuting and copying.
  std::array<std::vector<double>*, 11> fields() {
    return {&x, &y, &z, &vx, &vy, &vz, &ax, &ay, &az, &dissipated, &wall_work};
  }
  std::array<const std::vector<double>*, 11> fields() const {
    return {&x, &y, &z, &vx, &vy, &vz, &ax, &ay, &az, &dissipated, &wall_work};
  }
};

}  // namespace granvdw
