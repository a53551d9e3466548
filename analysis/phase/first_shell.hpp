#pragma once
// The coordination number counted to the first minimum of g(r) (thesis
// 2.6.2: "the search range for nearest neighbors is limited to the second
// peak of the g(r) plot"), with g(r) pooled over the frames of a run, and
// the second peak of g(r) that marks a liquid (thesis 4.2.2, fig. 4.5c).
//
// Per frame, every particle's neighbours are counted within each cut-off of
// a grid r_k = k dr (dr = g(r)'s bin width) up to the search range; the
// means of Z and Z^2 over all particles, and of Z over the dense part, are
// pooled per cut-off. After the last frame, on the 5-bin running mean of the
// pooled g(r):
// - first peak: the highest value in [0.9 d, 1.2 d] (the contact peak);
// - first minimum r_min: the upper edge of the first bin after the peak
//   that comes within three counting errors of the lowest value between the
//   peak and `search` d (a crystal's gap from 1.05 d to 1.4 d, where a few
//   gas pairs make noise, has its minimum at its start);
// - second peak: the largest local maximum after r_min, less g(r_min), less
//   twice the counting error of that difference (Poisson, pair counts), so
//   that a flat noisy g(r) reads <= 0.
// Z at r_min is then read off the pooled counts of that cut-off.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "density/rdf.hpp"
#include "frame.hpp"
#include "granvdw/neighbor_list.hpp"

namespace granvdw {

struct FirstShellResult {
  double r_peak = NAN, r_min = NAN;  // in diameters
  double g_min = NAN;                // smoothed g at r_min
  double second_peak = NAN;          // rise from g(r_min), less twice its error
  double z_mean = NAN, z_width = NAN, z_dense = NAN;  // Z within r_min: mean, std, dense-part mean
};

class FirstShell {
 public:
  // r_max, search and bin width in diameters; r_max is clipped to what the
  // first frame's box allows (RadialDistribution's limits). A box that
  // leaves no room beyond the search range (gap or width below ~2 search)
  // gets no g(r): too_small(), and a result of NaN.
  FirstShell(double r_max = 2.5, double search = 1.6, double bin = 0.02);

  // `dense[i]` marks the dense part of this frame.
  void accumulate(const Frame& frame, std::span<const std::uint8_t> dense);
  void reset();

  std::size_t frames() const { return frames_; }
  bool too_small() const { return too_small_; }
  // Pooled g(r) (bin centres in diameters); empty before the first frame.
  std::vector<double> r() const;
  std::vector<double> g() const;
  FirstShellResult result() const;

 private:
  double r_max_, search_, bin_;
  std::optional<RadialDistribution> rdf_;
  double d_ = 0;
  bool too_small_ = false;
  NeighborList neighbors_;
  std::vector<std::uint32_t> local_;
  // Per cut-off edge k (r < k bin d): sums over particles and frames.
  std::vector<double> z_sum_, z2_sum_, z_dense_sum_;
  std::uint64_t particles_ = 0, dense_ = 0;
  std::size_t frames_ = 0;
};

}  // namespace granvdw
