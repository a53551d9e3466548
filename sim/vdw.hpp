#pragma once
// Hamaker van der Waals attraction between two spheres as a function of the
// surface gap h (physics.md 2.2). Magnitudes; the force pulls the pair together.
#include <limits>

#include "granvdw/params.hpp"

namespace granvdw {

struct Vdw {
  VdwModel model = VdwModel::off;
  double h_cut = 0;       // no force at or beyond this gap
  double a = 0;           // shifted: d/c
  double A_s = 0;         // shifted: force constant, integral to h_cut = U0
  double Hd24 = 0;        // original: H d / 24
  double h0 = 0;          // original: inner cut-off
  double U0 = 0;

  explicit Vdw(const Params& p)
      : model(p.hamaker > 0 ? p.vdw : VdwModel::off), h_cut(p.h_cut), a(p.d / p.shift_c),
        A_s(p.A_shift), Hd24(p.hamaker * p.d / 24), h0(p.h0), U0(p.U0) {}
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

  // Potential, zero at h_cut, -U0 at contact, linear continuation in overlap.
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
