#pragma once
// Hamaker van der Waals attraction between two equal spheres of diameter d
// as a function of the surface gap h (docs/model.md 2.2; thesis eqs. 2.4, 2.18),
// its potential, and the well depth U0 and shifted-force constant A_s that
// the configuration's parameters give. Magnitudes: the force pulls the pair
// together, i.e. it is +|F| along n in the sign convention of
// contact_law.hpp.
//
// Original form (Hamaker's sphere-sphere attraction at small gap, effective
// radius d/4), plateau below the inner cut-off h0, nothing beyond h_cut:
//
//     |F| = H d / (24 max(h, h0)^2)          for h < h_cut
//
// Well depth from contact to the cut-off (plateau part plus the 1/h^2 part):
//
//     U0 = H d/(24 h0) + H d/24 (1/h0 - 1/h_cut)   (= H d/(12 h0) - H/6 for h_cut = d/4)
//
// Shifted form (same range, same well depth, integrable with dt = 1e-6 s):
//
//     |F_s| = A_s / (max(h, 0) + d/c)^2      for h < h_cut
//     A_s   = U0 / (c/d - 1/(h_cut + d/c))   so that integral_0^{h_cut} |F_s| dh = U0
//
// (= U0 d (c + 4)/c^2 for h_cut = d/4; the thesis's printed (2 + c)/c^2 is a
// typo, docs/model.md 7). Particle-wall vdW is neglected, as in the thesis.
//
// References: H. C. Hamaker, Physica 4, 1058 (1937),
// doi:10.1016/S0031-8914(37)80203-7; J. N. Israelachvili, Intermolecular and
// Surface Forces, 3rd ed. (Academic Press 2011), ch. 11 and 13 (sphere-sphere
// form F = H R_eff / (6 h^2), R_eff = d/4); Q. Bai, thesis, Goettingen 2018,
// eqs. 2.4, 2.18, 3.5 (h0 and the corrections of docs/model.md 2.2 and 7).
#include <limits>
#include <optional>

#include "granvdw/config.hpp"

namespace granvdw {

// The vdW part of the parameters (SI).
struct VdwParams {
  VdwModel model = VdwModel::off;
  double hamaker = 0;  // H, J; 0 if the model is off
  double h_cut = 0;    // range, surface gap
  double h0 = 0;       // inner cut-off of the original form
  double shift_c = 0;  // shape of the shifted form: its range d/c
  double U0 = 0;       // well depth from contact to h_cut, J
  double A_s = 0;      // shifted-force constant, J m
};

// U0 of either form, for any range h_cut.
inline double well_depth(double hamaker, double d, double h0, double h_cut) {
  return hamaker * d / (24 * h0) + hamaker * d / 24 * (1 / h0 - 1 / h_cut);
}

// A_s from integral_0^{h_cut} A_s/(h + d/c)^2 dh = U0.
inline double shifted_constant(double U0, double d, double shift_c, double h_cut) {
  const double a = d / shift_c;
  return U0 / (1 / a - 1 / (h_cut + a));
}

// The vdW part for spheres of diameter d; the range defaults to d/4.
inline VdwParams vdw_params(VdwModel model, double hamaker, std::optional<double> range, double h0, double shift_c,
                            double d) {
  VdwParams v;
  v.model = model;
  v.hamaker = model == VdwModel::off ? 0.0 : hamaker;
  v.h_cut = range.value_or(0.25 * d);
  v.h0 = h0;
  v.shift_c = shift_c;
  v.U0 = well_depth(v.hamaker, d, h0, v.h_cut);
  v.A_s = shifted_constant(v.U0, d, shift_c, v.h_cut);
  return v;
}

// The force law as the kernels evaluate it.
struct Vdw {
  VdwModel model = VdwModel::off;
  double h_cut = 0;       // no force at or beyond this gap
  double a = 0;           // shifted: d/c
  double A_s = 0;         // shifted: force constant, integral to h_cut = U0
  double Hd24 = 0;        // original: H d / 24
  double h0 = 0;          // original: inner cut-off
  double U0 = 0;

  Vdw(const VdwParams& p, double d)
      : model(p.hamaker > 0 ? p.model : VdwModel::off), h_cut(p.h_cut), a(d / p.shift_c), A_s(p.A_s),
        Hd24(p.hamaker * d / 24), h0(p.h0), U0(p.U0) {}
  Vdw() = default;

  double force(double h) const {
    if (h >= h_cut) return 0;
    switch (model) {
      case VdwModel::shifted: {
        const double s = (h > 0 ? h : 0) + a;  // constant during overlap
        return A_s / (s * s);
      }
      case VdwModel::original: {
        const double s = h > h0 ? h : h0;
        return Hd24 / (s * s);
      }
      case VdwModel::off: return 0;
    }
    return 0;
  }

  // force() as one branch-free formula for every model, for vectorised loops:
  // c / (max(h, lo) + a)^2 below h_cut, else 0. It rounds exactly as force()
  // does (adding a = 0 is exact), so both may serve the same pair. The
  // quotient is formed for every h, so that vector lanes may compute it.
  struct Uniform {
    double h_cut, lo, a, c;
    double force(double h) const {
      const double s = (h > lo ? h : lo) + a, f = c / (s * s);
      return h < h_cut ? f : 0.0;
    }
  };
  Uniform uniform() const {
    switch (model) {
      case VdwModel::shifted: return {h_cut, 0.0, a, A_s};
      case VdwModel::original: return {h_cut, h0, 0.0, Hd24};
      case VdwModel::off: break;
    }
    return {-std::numeric_limits<double>::infinity(), 0.0, 1.0, 0.0};
  }

  // Potential, zero at h_cut, -U0 at contact, linear continuation in overlap,
  // so that dU/dh = force(h) at every gap: the pull along n of contact_law.hpp.
  double energy(double h) const {
    if (h >= h_cut) return 0;
    switch (model) {
      case VdwModel::shifted:
        if (h >= 0) return -A_s * (1 / (h + a) - 1 / (h_cut + a));
        return -U0 + force(h) * h;
      case VdwModel::original:
        if (h > h0) return -Hd24 * (1 / h - 1 / h_cut);
        return -Hd24 * (1 / h0 - 1 / h_cut) + force(h) * (h - h0);
      case VdwModel::off: return 0;
    }
    return 0;
  }
};

}  // namespace granvdw
