#pragma once
// Radial distribution function g(r) (thesis eq. 2.19, docs/model.md section 5),
// accumulated over frames.
//
// Walls: distances use the minimum image in x and y and no images across z.
// The reference is an ideal gas of the same number of point centres spread
// uniformly over the accessible slab, of thickness H = (zhi - zlo) - d (a
// centre cannot come closer than d/2 to a wall). Near a wall part of a
// spherical shell around a centre lies outside that slab, so the ideal gas
// has fewer pairs there than in bulk; averaged over the centre's height the
// fraction of the shell of radius r that stays inside is 1 - r/(2H) for
// r <= H (derived in rdf.cpp). Normalising by that reduced ideal-gas count
// makes g = 1 for the ideal gas at every r, so the wall deficit does not read
// as structure. Every frame needs r_max <= H and r_max below half of lx and ly.
//
//   g(r) = <pairs at distance in [r, r + dr)> / <the same count for the ideal gas>
// Reference: M. P. Allen and D. J. Tildesley, Computer Simulation of Liquids,
// 2nd ed. (Oxford University Press, 2017), doi:10.1093/oso/9780198803195.001.0001,
// section 2.6; thesis 2.6.1, eq. 2.19.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "frame.hpp"

namespace granvdw {

class RadialDistribution {
 public:
  RadialDistribution(double r_max, std::size_t nbins);

  void compute(const Frame& frame);     // reset() and accumulate(frame)
  void accumulate(const Frame& frame);  // adds one frame
  void reset();

  double r_max() const { return r_max_; }
  std::size_t frames() const { return frames_; }
  std::vector<double> r() const;  // bin centres (m)
  // Pairs found in each bin over all frames, each pair once; their Poisson
  // error gives that of g: sigma_g = g / sqrt(pair_counts).
  const std::vector<std::uint64_t>& pair_counts() const { return pairs_; }
  // Accumulated pairs over the accumulated ideal-gas expectation, per bin;
  // zero before the first frame.
  std::vector<double> g() const;

 private:
  double r_max_, dr_;
  std::vector<std::uint64_t> pairs_;
  std::vector<double> ideal_pairs_;
  std::size_t frames_ = 0;
};

}  // namespace granvdw
