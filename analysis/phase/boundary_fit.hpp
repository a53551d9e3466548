#pragma once
// The RCP-G/PC-G boundary against the restitution coefficient (thesis 6,
// fig. 6.2): c1 A^c2 = 1 - eps^2. The boundary is located in A (a sweep
// brackets it between two amplitudes), so the fit is of
//
//   A_b(eps) = ((1 - eps^2) / c1)^(1 / c2)
//
// to the boundary amplitudes, weighted by their errors, with GSL's
// trust-region Levenberg-Marquardt (gsl_multifit_nlinear), started from the
// straight line through ln(1 - eps^2) against ln A. Parameter errors are the
// square roots of the covariance diagonal scaled by chi^2 / dof, as for
// errors known only up to a factor (the half-width of a grid bracket is not
// a standard deviation).
#include <cstddef>
#include <span>

namespace granvdw {

struct BoundaryPoint {
  double restitution = 0;  // eps
  double amplitude = 0;    // A/d on the boundary
  double sigma = 0;        // its error (> 0)
};

class BoundaryFit {
 public:
  // Needs at least three points at two or more distinct eps in (0, 1).
  // Throws granvdw::Error when the fit does not converge.
  void compute(std::span<const BoundaryPoint> points);

  double c1() const { return c_[0]; }
  double c2() const { return c_[1]; }
  double c1_error() const { return error_[0]; }
  double c2_error() const { return error_[1]; }
  double correlation() const { return correlation_; }  // of c1 and c2
  double chi2() const { return chi2_; }
  std::size_t dof() const { return dof_; }
  // The fitted boundary amplitude (A/d) at restitution eps.
  double amplitude_at(double eps) const;

 private:
  double c_[2] = {0, 0}, error_[2] = {0, 0};
  double correlation_ = 0, chi2_ = 0;
  std::size_t dof_ = 0;
};

}  // namespace granvdw
