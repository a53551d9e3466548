#include "order/connection.hpp"

#include <cmath>
#include <complex>
#include <string>

#include "granvdw/error.hpp"

namespace granvdw {
namespace {
constexpr int kL = 6;
constexpr std::size_t kWidth = 2 * kL + 1;
}  // namespace

ConnectionNumber::ConnectionNumber(double d_c, int xi_min) : d_c_(d_c), xi_min_(xi_min) {
  if (!(d_c >= -1 && d_c <= 1)) fail("ConnectionNumber", "d_c must lie in [-1, 1]");
  if (xi_min < 0) fail("ConnectionNumber", "xi_min must not be negative");
}

void ConnectionNumber::compute(const Steinhardt& order, const NeighborList& neighbors) {
  const std::size_t n = neighbors.size();
  if (order.size() != n)
    fail("ConnectionNumber", "bond order of " + std::to_string(order.size()) +
                                 " particles for a neighbour list of " + std::to_string(n));
  const std::span<const std::complex<double>> q = order.qlm(kL);
  std::vector<double> magnitude(n);  // |q_6(i)|
  xi_.resize(n);
  solid_.resize(n);
#pragma omp parallel
  {
#pragma omp for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
      double s = 0;
      for (std::size_t k = 0; k < kWidth; ++k) s += std::norm(q[i * kWidth + k]);
      magnitude[i] = std::sqrt(s);
    }
#pragma omp for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
      int connected = 0;
      const std::complex<double>* qi = q.data() + i * kWidth;
      for (const std::uint32_t j : neighbors.of(i)) {
        const double norms = magnitude[i] * magnitude[j];
        if (norms == 0) continue;
        const std::complex<double>* qj = q.data() + j * kWidth;
        double dot = 0;
        for (std::size_t k = 0; k < kWidth; ++k)
          dot += qi[k].real() * qj[k].real() + qi[k].imag() * qj[k].imag();
        if (dot / norms > d_c_) ++connected;
      }
      xi_[i] = connected;
      solid_[i] = connected >= xi_min_;
    }
  }
}

}  // namespace granvdw
