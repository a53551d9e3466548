#include "order/steinhardt.hpp"

#include <gsl/gsl_sf_coupling.h>
#include <gsl/gsl_sf_legendre.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "granvdw/error.hpp"

namespace granvdw {
namespace {

// Bond-order analyses use l up to about 12; anything far beyond is a typo.
constexpr int kMaxL = 32;
// Below this q_l is round-off of a vanishing q_l (the q_4 of an icosahedron),
// whose w_l hat would be noise: it is reported as 0.
constexpr double kZeroQ = 1e-12;

double norm2(const std::complex<double>* q, int l) {
  double s = 0;
  for (int k = 0; k <= 2 * l; ++k) s += std::norm(q[k]);
  return s;
}

}  // namespace

Steinhardt::Steinhardt(std::vector<int> ls) : ls_(std::move(ls)) {
  if (ls_.empty()) fail("Steinhardt", "no l given");
  for (std::size_t k = 0; k < ls_.size(); ++k) {
    const int l = ls_[k];
    if (l < 0 || l > kMaxL)
      fail("Steinhardt", "l = " + std::to_string(l) + " is outside 0.." + std::to_string(kMaxL));
    if (std::find(ls_.begin(), ls_.begin() + k, l) != ls_.begin() + k)
      fail("Steinhardt", "l = " + std::to_string(l) + " given twice");
    lmax_ = std::max(lmax_, l);

    Order o;
    o.l = l;
    o.plm_offset = gsl_sf_legendre_array_index(l, 0);
    // w_l sums (l l l; m1 m2 m3) q_m1 q_m2 q_m3 over m1 + m2 + m3 = 0. The
    // product is symmetric in the m's and the 3j symbol is multiplied by
    // (-1)^(3l) under exchange of two columns: for odd l the terms cancel
    // (w_l = 0), for even l one ordered triple m1 <= m2 <= m3 stands for all
    // its distinct permutations.
    if (l % 2 == 0)
      for (int m1 = -l; m1 <= 0; ++m1)
        for (int m2 = m1;; ++m2) {
          const int m3 = -m1 - m2;
          if (m3 < m2) break;
          if (m3 > l) continue;
          const double c = gsl_sf_coupling_3j(2 * l, 2 * l, 2 * l, 2 * m1, 2 * m2, 2 * m3);
          const int permutations = m1 == m3 ? 1 : (m1 == m2 || m2 == m3) ? 3 : 6;
          if (c != 0) o.three_j.push_back({m1 + l, m2 + l, m3 + l, permutations * c});
        }
    orders_.push_back(std::move(o));
  }
}

const Steinhardt::Order& Steinhardt::order(int l) const {
  for (const Order& o : orders_)
    if (o.l == l) return o;
  fail("Steinhardt", "l = " + std::to_string(l) + " was not computed");
}

BondOrder Steinhardt::invariants(const Order& o, const std::complex<double>* q) {
  const double s = norm2(q, o.l);
  const double ql = std::sqrt(4 * std::numbers::pi / (2 * o.l + 1) * s);
  if (ql < kZeroQ) return {ql, 0};
  double w = 0;
  for (const ThreeJ& t : o.three_j) w += t.value * (q[t.a] * q[t.b] * q[t.c]).real();
  return {ql, w / (s * std::sqrt(s))};
}

void Steinhardt::compute(const Frame& frame, const NeighborList& neighbors) {
  const std::size_t n = frame.size();
  if (neighbors.size() != n)
    fail("Steinhardt", "neighbour list has " + std::to_string(neighbors.size()) +
                           " rows for " + std::to_string(n) + " particles");
  const Box& box = frame.box;
  nb_.resize(n);
  for (Order& o : orders_) {
    o.qlm.assign(n * (2 * o.l + 1), {});
    o.ql.resize(n);
    o.wl.resize(n);
    o.qlbar.resize(n);
  }
  const std::size_t nplm = gsl_sf_legendre_array_n(lmax_);

  bool coincident = false;
#pragma omp parallel reduction(|| : coincident)
  {
    // One Legendre evaluation up to lmax per bond serves every l.
    std::vector<double> plm(nplm);
    std::vector<std::complex<double>> eimphi(lmax_ + 1);
#pragma omp for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
      const auto row = neighbors.of(i);
      nb_[i] = static_cast<std::uint32_t>(row.size());
      for (const std::uint32_t j : row) {
        double dx = frame.x[j] - frame.x[i], dy = frame.y[j] - frame.y[i];
        const double dz = frame.z[j] - frame.z[i];
        box.minimum_image(dx, dy);
        const double rho2 = dx * dx + dy * dy, r = std::sqrt(rho2 + dz * dz);
        if (r == 0) {
          coincident = true;
          continue;
        }
        const double rho = std::sqrt(rho2);
        const std::complex<double> e1 = rho > 0 ? std::complex<double>(dx / rho, dy / rho) : 1.0;
        eimphi[0] = 1;
        for (int m = 1; m <= lmax_; ++m) eimphi[m] = eimphi[m - 1] * e1;
        gsl_sf_legendre_array_e(GSL_SF_LEGENDRE_SPHARM, lmax_, std::clamp(dz / r, -1.0, 1.0), -1,
                                plm.data());
        for (Order& o : orders_) {
          std::complex<double>* q = o.qlm.data() + i * (2 * o.l + 1) + o.l;
          const double* p = plm.data() + o.plm_offset;
          for (int m = 0; m <= o.l; ++m) q[m] += p[m] * eimphi[m];
        }
      }
      const double inv = row.empty() ? 0 : 1.0 / static_cast<double>(row.size());
      for (Order& o : orders_) {
        std::complex<double>* q = o.qlm.data() + i * (2 * o.l + 1) + o.l;
        for (int m = 0; m <= o.l; ++m) q[m] *= inv;
        for (int m = 1; m <= o.l; ++m) q[-m] = (m % 2 ? -1.0 : 1.0) * std::conj(q[m]);
        const BondOrder b = invariants(o, q - o.l);
        o.ql[i] = b.q;
        o.wl[i] = b.w;
      }
    }
  }
  if (coincident) fail("Steinhardt", "two neighbouring particles are at the same position");

#pragma omp parallel
  {
    std::vector<std::complex<double>> sum(2 * lmax_ + 1);
#pragma omp for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
      const auto row = neighbors.of(i);
      for (Order& o : orders_) {
        const std::size_t w = 2 * o.l + 1;
        std::copy_n(o.qlm.data() + i * w, w, sum.data());
        for (const std::uint32_t j : row)
          for (std::size_t k = 0; k < w; ++k) sum[k] += o.qlm[j * w + k];
        const double s = norm2(sum.data(), o.l) / ((row.size() + 1.0) * (row.size() + 1.0));
        o.qlbar[i] = std::sqrt(4 * std::numbers::pi / (2 * o.l + 1) * s);
      }
    }
  }
  for (Order& o : orders_) o.all = mean_over(o, {});
}

BondOrder Steinhardt::mean_over(const Order& o, std::span<const std::uint8_t> mask) const {
  const std::size_t w = 2 * o.l + 1;
  std::vector<std::complex<double>> sum(w);
  double bonds = 0;
  for (std::size_t i = 0; i < nb_.size(); ++i) {
    if (!mask.empty() && !mask[i]) continue;
    const double b = nb_[i];
    for (std::size_t k = 0; k < w; ++k) sum[k] += b * o.qlm[i * w + k];
    bonds += b;
  }
  if (bonds == 0) return {};
  for (auto& s : sum) s /= bonds;
  return invariants(o, sum.data());
}

BondOrder Steinhardt::global(int l, std::span<const std::uint8_t> mask) const {
  if (mask.size() != size())
    fail("Steinhardt", "mask has " + std::to_string(mask.size()) + " entries for " +
                           std::to_string(size()) + " particles");
  return mean_over(order(l), mask);
}

}  // namespace granvdw
