#pragma once
// Steinhardt bond-order parameters (docs/model.md section 5): per particle q_l,
// w_l hat and the Lechner-Dellago average qbar_l; globally the bond-weighted
// Q_l and W_l hat, over all particles or a subset (the bulk of a crystal, the
// dense part of a plug).
//
//   q_lm(i) = (1 / N_b(i)) sum_{j in nb(i)} Y_lm(r_ij),
//   q_l(i)  = sqrt(4 pi / (2l + 1) sum_m |q_lm(i)|^2),
//   w_l(i)  = sum_{m1+m2+m3=0} (l l l; m1 m2 m3) q_lm1 q_lm2 q_lm3 / (sum_m |q_lm|^2)^(3/2)
//             (w_l hat, with Wigner 3j symbols),
//   qbar_lm(i) = (q_lm(i) + sum_{j in nb(i)} q_lm(j)) / (N_b(i) + 1), qbar_l from it as q_l,
//   Q_lm = sum_i N_b(i) q_lm(i) / sum_i N_b(i), Q_l and W_l hat from Q_lm likewise.
// References: P. J. Steinhardt, D. R. Nelson and M. Ronchetti, Phys. Rev. B
// 28, 784 (1983), doi:10.1103/PhysRevB.28.784 (q_l, w_l, the global Q_l);
// W. Lechner and C. Dellago, J. Chem. Phys. 129, 114707 (2008),
// doi:10.1063/1.2977970 (qbar_l); thesis 2.6.3, table 2.2 (reference values).
//
// Conventions: Y_lm with the Condon-Shortley phase, Y_l,-m = (-1)^m conj(Y_lm).
// A particle without neighbours has q_lm = 0, hence q_l = w_l = 0 (the gas
// peak at q6 = 0); its qbar_lm = q_lm / (0 + 1) = 0 as well. w_l hat, 0/0
// where q_l vanishes, is 0 where q_l < 1e-12 (e.g. w_4 of an icosahedron);
// for odd l it vanishes identically.
// The coordination Z(i) = N_b(i) is the neighbour list's count(i); it is not
// repeated here.
#include <complex>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "frame.hpp"
#include "granvdw/neighbor_list.hpp"

namespace granvdw {

// The rotational invariants of one set of q_lm.
struct BondOrder {
  double q = 0;  // sqrt(4 pi/(2l+1) sum_m |q_lm|^2)
  double w = 0;  // w_l hat
};

class Steinhardt {
 public:
  explicit Steinhardt(std::vector<int> ls = {4, 6});

  // Bonds are the rows of `neighbors` (the full list built for `frame`), as
  // minimum-image vectors in x and y.
  void compute(const Frame& frame, const NeighborList& neighbors);

  const std::vector<int>& ls() const { return ls_; }
  std::size_t size() const { return nb_.size(); }

  std::span<const double> ql(int l) const { return order(l).ql; }
  std::span<const double> wl(int l) const { return order(l).wl; }
  std::span<const double> qlbar(int l) const { return order(l).qlbar; }
  // q_lm of every particle, 2l + 1 values each: particle i, m = -l..l at
  // index i (2l + 1) + m + l.
  std::span<const std::complex<double>> qlm(int l) const { return order(l).qlm; }
  std::span<const std::complex<double>> qlm(int l, std::size_t i) const {
    const std::size_t w = 2 * static_cast<std::size_t>(l) + 1;
    return qlm(l).subspan(i * w, w);
  }

  // Q_l and W_l hat over all particles.
  double Ql(int l) const { return order(l).all.q; }
  double Wl(int l) const { return order(l).all.w; }
  // Over the particles with mask[i] != 0: Q_lm = sum_i N_b(i) q_lm(i) /
  // sum_i N_b(i), i.e. the mean of Y_lm over their bonds. Zero if they have
  // no bonds.
  BondOrder global(int l, std::span<const std::uint8_t> mask) const;

 private:
  struct ThreeJ {
    int a, b, c;   // m1 + l, m2 + l, m3 + l with m1 + m2 + m3 = 0
    double value;  // the 3j symbol times the number of permutations of (m1, m2, m3)
  };
  struct Order {
    int l = 0;
    std::size_t plm_offset = 0;  // of P_l0 in GSL's Legendre array
    std::vector<ThreeJ> three_j;
    std::vector<std::complex<double>> qlm;
    std::vector<double> ql, wl, qlbar;
    BondOrder all;
  };

  const Order& order(int l) const;
  static BondOrder invariants(const Order& o, const std::complex<double>* qlm);
  // Empty mask: all particles.
  BondOrder mean_over(const Order& o, std::span<const std::uint8_t> mask) const;

  std::vector<int> ls_;
  int lmax_ = 0;
  std::vector<Order> orders_;
  std::vector<std::uint32_t> nb_;
};

}  // namespace granvdw
