#pragma once
// Number density and filling fraction profiles along x or z, accumulated over
// frames, with their Fourier modes (docs/model.md section 5): along x a plug
// (phase separation) shows as a strong first mode, a homogeneous gas does not;
// along z the profile shows the waves between the walls.
//
// x is the lab frame coordinate, wrapped into [0, lx). z is measured from the
// bottom wall, z - zlo in [0, zhi - zlo], so the walls' motion does not smear
// the profile. Bins span the whole box: their volume is
// (lx / nbins) ly (zhi - zlo) along x and lx ly (zhi - zlo) / nbins along z,
// so the mean of phi over the bins is the mean filling fraction
// N (pi/6) d^3 / (lx ly L). Every frame must have the box and diameter of
// the first one (the walls move together; L is fixed).
//
// Fourier modes are taken per frame and their moduli averaged: a plug that
// drifts along x between frames would blur the accumulated profile and its
// modes, but not the per-frame |c_k|.
//
//   n(b) = N(b) / V_b,  phi(b) = n(b) (pi/6) d^3,
//   a_k = |sum_b N(b) e^{-2 pi i k b / nbins}| / sum_b N(b)   (per frame, then averaged),
// N(b) the centres in bin b. No primary source: the plug of the thesis
// (chapter 4, fig. 4.1) and its waves, told apart by these profiles.
//
// The FFTW plan is made in the constructor, which FFTW does not allow to run
// concurrently: construct profiles outside parallel regions.
#include <complex>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <type_traits>
#include <vector>

#include <fftw3.h>

#include "frame.hpp"

namespace granvdw {

enum class ProfileAxis { x, z };

class DensityProfile {
 public:
  DensityProfile(ProfileAxis axis, std::size_t nbins);

  void compute(const Frame& frame);     // reset() and accumulate(frame)
  // Throws granvdw::Error for a frame whose box or diameter differs from the
  // first one's, or with a centre outside [zlo, zhi].
  void accumulate(const Frame& frame);
  void reset();

  ProfileAxis axis() const { return axis_; }
  std::size_t nbins() const { return counts_.size(); }
  std::size_t frames() const { return frames_; }
  std::vector<double> position() const;  // bin centres (m); empty before the first frame
  // Centres per bin summed over frames.
  const std::vector<std::uint64_t>& counts() const { return counts_; }
  std::vector<double> number_density() const;   // frame mean (m^-3)
  std::vector<double> filling_fraction() const;  // frame mean of n_bin (pi/6) d^3 / V_bin

  // Frame mean of |c_k| / c_0 for k = 0..nbins/2, c_k = sum_b n_b
  // exp(-2 pi i k b / nbins) the DFT of one frame's counts. A density
  // 1 + a cos(2 pi k x / l) gives |c_k| / c_0 = (a/2) sinc(pi k / nbins), the
  // sinc from averaging over a bin.
  std::vector<double> amplitudes() const;
  // The k >= 1 with the largest amplitude (ties: the lowest); 0 before the first frame.
  std::size_t dominant_mode() const;

 private:
  struct PlanDeleter {
    void operator()(fftw_plan p) const { fftw_destroy_plan(p); }
  };

  double bin_volume() const;

  ProfileAxis axis_;
  std::vector<std::uint64_t> counts_;
  std::vector<double> amplitude_sum_;
  std::vector<double> fft_in_;
  std::vector<std::complex<double>> fft_out_;
  std::unique_ptr<std::remove_pointer_t<fftw_plan>, PlanDeleter> plan_;
  Box box_;
  double diameter_ = 0;
  std::size_t frames_ = 0;
};

}  // namespace granvdw
