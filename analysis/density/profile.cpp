#include "density/profile.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "granvdw/error.hpp"

namespace granvdw {
namespace {

bool same(double a, double b) { return std::abs(a - b) <= 1e-9 * std::max(std::abs(a), std::abs(b)); }

}  // namespace

DensityProfile::DensityProfile(ProfileAxis axis, std::size_t nbins)
    : axis_(axis), counts_(nbins, 0), amplitude_sum_(nbins / 2 + 1, 0.0), fft_in_(nbins, 0.0),
      fft_out_(nbins / 2 + 1) {
  if (nbins < 2) fail("density profile", "needs at least 2 bins");
  // FFTW_ESTIMATE leaves the arrays alone and gives the same plan every run.
  plan_.reset(fftw_plan_dft_r2c_1d(static_cast<int>(nbins), fft_in_.data(),
                                   reinterpret_cast<fftw_complex*>(fft_out_.data()),
                                   FFTW_ESTIMATE));
  if (!plan_) fail("density profile", "FFTW could not make a plan");
}

void DensityProfile::reset() {
  std::fill(counts_.begin(), counts_.end(), 0);
  std::fill(amplitude_sum_.begin(), amplitude_sum_.end(), 0.0);
  box_ = Box{};
  diameter_ = 0;
  frames_ = 0;
}

void DensityProfile::compute(const Frame& frame) {
  reset();
  accumulate(frame);
}

void DensityProfile::accumulate(const Frame& frame) {
  const std::string where = "density profile, frame at step " + std::to_string(frame.step);
  const Box& box = frame.box;
  if (frames_ == 0) {
    if (!(box.lx > 0 && box.ly > 0 && box.lz() > 0)) fail(where, "the box has no volume");
    box_ = box;
    diameter_ = frame.diameter;
  } else if (!same(box.lx, box_.lx) || !same(box.ly, box_.ly) || !same(box.lz(), box_.lz()) ||
             !same(frame.diameter, diameter_)) {
    fail(where, "box or diameter differs from the first accumulated frame");
  }
  if (frame.size() == 0) fail(where, "no particles");

  const std::size_t nb = nbins();
  const double nbd = static_cast<double>(nb);
  std::fill(fft_in_.begin(), fft_in_.end(), 0.0);
  for (std::size_t i = 0; i < frame.size(); ++i) {
    double s;  // position in units of the profile length, in [0, 1]
    if (axis_ == ProfileAxis::x) {
      s = Box::wrap(frame.x[i], box.lx) / box.lx;
    } else {
      s = (frame.z[i] - box.zlo) / box.lz();
      if (!(s >= 0 && s <= 1))
        fail(where, "particle " + std::to_string(i) + " lies outside the walls");
    }
    fft_in_[std::min(static_cast<std::size_t>(s * nbd), nb - 1)] += 1;
  }
  for (std::size_t b = 0; b < nb; ++b) counts_[b] += static_cast<std::uint64_t>(fft_in_[b]);

  fftw_execute(plan_.get());
  const double c0 = fft_out_[0].real();
  for (std::size_t k = 0; k < amplitude_sum_.size(); ++k) amplitude_sum_[k] += std::abs(fft_out_[k]) / c0;
  ++frames_;
}

double DensityProfile::bin_volume() const {
  return box_.lx * box_.ly * box_.lz() / static_cast<double>(nbins());
}

std::vector<double> DensityProfile::position() const {
  if (frames_ == 0) return {};
  const double length = axis_ == ProfileAxis::x ? box_.lx : box_.lz();
  std::vector<double> p(nbins());
  for (std::size_t b = 0; b < p.size(); ++b)
    p[b] = (static_cast<double>(b) + 0.5) * length / static_cast<double>(nbins());
  return p;
}

std::vector<double> DensityProfile::number_density() const {
  std::vector<double> n(nbins(), 0.0);
  if (frames_ == 0) return n;
  const double norm = 1.0 / (static_cast<double>(frames_) * bin_volume());
  for (std::size_t b = 0; b < n.size(); ++b) n[b] = static_cast<double>(counts_[b]) * norm;
  return n;
}

std::vector<double> DensityProfile::filling_fraction() const {
  std::vector<double> phi = number_density();
  const double particle_volume = std::numbers::pi / 6 * diameter_ * diameter_ * diameter_;
  for (double& p : phi) p *= particle_volume;
  return phi;
}

std::vector<double> DensityProfile::amplitudes() const {
  std::vector<double> a(amplitude_sum_.size(), 0.0);
  if (frames_ == 0) return a;
  for (std::size_t k = 0; k < a.size(); ++k) a[k] = amplitude_sum_[k] / static_cast<double>(frames_);
  return a;
}

std::size_t DensityProfile::dominant_mode() const {
  if (frames_ == 0) return 0;
  std::size_t best = 1;
  for (std::size_t k = 2; k < amplitude_sum_.size(); ++k)
    if (amplitude_sum_[k] > amplitude_sum_[best]) best = k;
  return best;
}

}  // namespace granvdw
