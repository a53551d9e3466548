#pragma once
// ten Wolde-Frenkel connection number (docs/model.md section 5, thesis eq.
// 2.24-2.25): a bond i-j is "connected" when the q_6m of both ends are nearly
// parallel, d_6(i,j) = Re sum_m q_6m(i) q_6m(j)* / (|q_6(i)| |q_6(j)|) > d_c
// with |q_6| = sqrt(sum_m |q_6m|^2); xi(i) counts the connected bonds of i and
// i is solid-like when xi(i) >= xi_min (thesis 2.6.4 prints <=, a typo).
// A bond to a particle whose q_6m all vanish is never connected.
// References: P. R. ten Wolde, M. J. Ruiz-Montero and D. Frenkel, Phys. Rev.
// Lett. 75, 2714 (1995), doi:10.1103/PhysRevLett.75.2714, and J. Chem. Phys.
// 104, 9932 (1996), doi:10.1063/1.471721 (d_6 and the solid-like criterion).
#include <cstdint>
#include <span>
#include <vector>

#include "granvdw/neighbor_list.hpp"
#include "order/steinhardt.hpp"

namespace granvdw {

class ConnectionNumber {
 public:
  explicit ConnectionNumber(double d_c = 0.8, int xi_min = 6);

  // `order` holds l = 6 and was computed with `neighbors`.
  void compute(const Steinhardt& order, const NeighborList& neighbors);

  double d_c() const { return d_c_; }
  int xi_min() const { return xi_min_; }
  std::span<const int> xi() const { return xi_; }
  // 1 for solid-like particles, 0 otherwise; usable as a Steinhardt::global
  // or SolidClusters mask.
  std::span<const std::uint8_t> solid() const { return solid_; }

 private:
  double d_c_;
  int xi_min_;
  std::vector<int> xi_;
  std::vector<std::uint8_t> solid_;
};

}  // namespace granvdw
