#include "phase/energy_scale.hpp"

#include <cmath>

#include "granvdw/error.hpp"

namespace granvdw {

double granular_temperature(const Params& p, double amplitude_d, double phi) {
  if (!(phi > 0 && phi < 1)) fail("energy scale", "the filling fraction must lie in (0, 1)");
  if (!(amplitude_d > 0)) fail("energy scale", "the drive amplitude must be positive");
  const double a_omega = amplitude_d * p.particles.d * p.drive.omega;
  const double e_vib = 0.5 * p.particles.m * a_omega * a_omega;
  const double knudsen = (0.5 * p.particles.d / (6 * phi)) / p.slab.L;
  return 2 * knudsen * e_vib / (1 - p.contact.eps_pair * p.contact.eps_pair);
}

void EnergyScaleMap::compute(const Params& p, std::vector<double> amplitudes_d, std::vector<double> fillings) {
  if (p.vdw.model == VdwModel::off || !(p.vdw.U0 > 0))
    fail("energy scale", "the configuration has no van der Waals well (vdw.model = \"off\")");
  amplitudes_ = std::move(amplitudes_d);
  fillings_ = std::move(fillings);
  u_vdw_ = p.vdw.U0;
  ln_ratio_.resize(amplitudes_.size() * fillings_.size());
  for (std::size_t j = 0; j < fillings_.size(); ++j)
    for (std::size_t i = 0; i < amplitudes_.size(); ++i)
      ln_ratio_[j * amplitudes_.size() + i] = std::log(granular_temperature(p, amplitudes_[i], fillings_[j]) / u_vdw_);
}

}  // namespace granvdw
