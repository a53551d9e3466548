#pragma once
// Where to look for cohesion effects (thesis 3.3, eq. 3.4-3.7; docs/model.md
// section 6): the granular temperature the drive would sustain without
// cohesion against the van der Waals well depth,
//
//   T_g = 2 Kn E_vib / (1 - eps^2),  E_vib = m (A omega)^2 / 2,
//   Kn = l_m / L,  l_m = R / (6 phi),
//
// and U_vdw = U0 of docs/model.md 2.2. The interesting region is
// -1 <= ln(T_g / U_vdw) <= 1 (thesis fig. 3.5).
#include <cstddef>
#include <vector>

#include "granvdw/params.hpp"

namespace granvdw {

// amplitude_d in diameters; the rest (m, omega, L, eps, d) from `p`.
double granular_temperature(const Params& p, double amplitude_d, double phi);

class EnergyScaleMap {
 public:
  // Throws granvdw::Error when `p` has no van der Waals well (model "off").
  void compute(const Params& p, std::vector<double> amplitudes_d, std::vector<double> fillings);

  const std::vector<double>& amplitudes() const { return amplitudes_; }  // A/d
  const std::vector<double>& fillings() const { return fillings_; }      // phi
  double well_depth() const { return u_vdw_; }                            // J
  // ln(T_g / U_vdw) at amplitudes()[i], fillings()[j].
  double ln_ratio(std::size_t i, std::size_t j) const { return ln_ratio_[j * amplitudes_.size() + i]; }

 private:
  std::vector<double> amplitudes_, fillings_, ln_ratio_;
  double u_vdw_ = 0;
};

}  // namespace granvdw
