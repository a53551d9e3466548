#include "phase/boundary_fit.hpp"

#include <gsl/gsl_blas.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_multifit_nlinear.h>

#include <cmath>
#include <memory>
#include <set>

#include "granvdw/error.hpp"

namespace granvdw {
namespace {

// The fit runs in u = ln c1 so that c1 stays positive:
// A_b = exp((ln(1 - eps^2) - u) / c2).
double model(double eps, double u, double c2) { return std::exp((std::log(1 - eps * eps) - u) / c2); }

int residuals(const gsl_vector* x, void* data, gsl_vector* f) {
  const auto& pts = *static_cast<std::span<const BoundaryPoint>*>(data);
  const double u = gsl_vector_get(x, 0), c2 = gsl_vector_get(x, 1);
  for (std::size_t i = 0; i < pts.size(); ++i)
    gsl_vector_set(f, i, (model(pts[i].restitution, u, c2) - pts[i].amplitude) / pts[i].sigma);
  return GSL_SUCCESS;
}

int jacobian(const gsl_vector* x, void* data, gsl_matrix* j) {
  const auto& pts = *static_cast<std::span<const BoundaryPoint>*>(data);
  const double u = gsl_vector_get(x, 0), c2 = gsl_vector_get(x, 1);
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const double ly = std::log(1 - pts[i].restitution * pts[i].restitution);
    const double a = model(pts[i].restitution, u, c2) / pts[i].sigma;
    gsl_matrix_set(j, i, 0, -a / c2);
    gsl_matrix_set(j, i, 1, -a * (ly - u) / (c2 * c2));
  }
  return GSL_SUCCESS;
}

struct WorkspaceDeleter {
  void operator()(gsl_multifit_nlinear_workspace* w) const { gsl_multifit_nlinear_free(w); }
};
struct MatrixDeleter {
  void operator()(gsl_matrix* m) const { gsl_matrix_free(m); }
};

}  // namespace

void BoundaryFit::compute(std::span<const BoundaryPoint> points) {
  const char* where = "boundary fit";
  std::set<double> distinct;
  for (const BoundaryPoint& p : points) {
    if (!(p.restitution > 0 && p.restitution < 1)) fail(where, "a restitution coefficient lies outside (0, 1)");
    if (!(p.amplitude > 0)) fail(where, "a boundary amplitude is not positive");
    if (!(p.sigma > 0 && std::isfinite(p.sigma))) fail(where, "a boundary point has no positive error");
    distinct.insert(p.restitution);
  }
  if (points.size() < 3 || distinct.size() < 2)
    fail(where, "needs at least three boundary points at two or more restitution coefficients (" +
                    std::to_string(points.size()) + " found)");

  // Start: least squares of ln(1 - eps^2) = u + c2 ln A.
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  const double n = static_cast<double>(points.size());
  for (const BoundaryPoint& p : points) {
    const double x = std::log(p.amplitude), y = std::log(1 - p.restitution * p.restitution);
    sx += x;
    sy += y;
    sxx += x * x;
    sxy += x * y;
  }
  const double denom = n * sxx - sx * sx;
  double c2 = denom > 0 ? (n * sxy - sx * sy) / denom : 1;
  if (!(std::fabs(c2) > 1e-3)) c2 = 1;
  double start[2] = {(sy - c2 * sx) / n, c2};

  std::span<const BoundaryPoint> data = points;
  gsl_multifit_nlinear_fdf fdf{};
  fdf.f = residuals;
  fdf.df = jacobian;
  fdf.n = points.size();
  fdf.p = 2;
  fdf.params = &data;
  gsl_multifit_nlinear_parameters params = gsl_multifit_nlinear_default_parameters();
  std::unique_ptr<gsl_multifit_nlinear_workspace, WorkspaceDeleter> w(
      gsl_multifit_nlinear_alloc(gsl_multifit_nlinear_trust, &params, fdf.n, fdf.p));
  gsl_vector_view x0 = gsl_vector_view_array(start, 2);
  gsl_multifit_nlinear_init(&x0.vector, &fdf, w.get());
  int info = 0;
  gsl_error_handler_t* previous = gsl_set_error_handler_off();
  const int status = gsl_multifit_nlinear_driver(500, 1e-12, 1e-12, 0.0, nullptr, nullptr, &info, w.get());
  gsl_set_error_handler(previous);
  if (status != GSL_SUCCESS) fail(where, std::string("did not converge: ") + gsl_strerror(status));

  const gsl_vector* x = gsl_multifit_nlinear_position(w.get());
  const gsl_vector* f = gsl_multifit_nlinear_residual(w.get());
  std::unique_ptr<gsl_matrix, MatrixDeleter> covar(gsl_matrix_alloc(2, 2));
  gsl_multifit_nlinear_covar(gsl_multifit_nlinear_jac(w.get()), 0.0, covar.get());
  gsl_blas_ddot(f, f, &chi2_);
  dof_ = points.size() - 2;
  const double scale = chi2_ / static_cast<double>(dof_);

  const double u = gsl_vector_get(x, 0);
  c_[0] = std::exp(u);
  c_[1] = gsl_vector_get(x, 1);
  const double var_u = gsl_matrix_get(covar.get(), 0, 0) * scale;
  const double var_c2 = gsl_matrix_get(covar.get(), 1, 1) * scale;
  error_[0] = c_[0] * std::sqrt(var_u);  // delta method through c1 = exp(u)
  error_[1] = std::sqrt(var_c2);
  const double cov = gsl_matrix_get(covar.get(), 0, 1) * scale;
  correlation_ = var_u > 0 && var_c2 > 0 ? cov / std::sqrt(var_u * var_c2) : 0;
}

double BoundaryFit::amplitude_at(double eps) const { return model(eps, std::log(c_[0]), c_[1]); }

}  // namespace granvdw
