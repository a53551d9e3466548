#pragma once
// A fixed-range histogram accumulated over frames: the distribution of
// phi_loc over the last steady snapshots, and its dense-mode peak phi_pmax
// (docs/model.md section 5).
//
// Bins cover [lo, hi] with equal widths, the last one closed (a bounded
// quantity's maximum, q6 = 1 or phi_loc = 1, is in range). Values below lo
// or above hi are not dropped: they are counted as underflow and overflow, so a caller can
// tell a range that is too narrow from an empty one. NaN is an error.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

namespace granvdw {

struct BinCounts {
  std::vector<std::uint64_t> bins;
  std::uint64_t underflow = 0, overflow = 0;

  std::uint64_t in_range() const;  // sum of bins
};

class Histogram {
 public:
  Histogram(double lo, double hi, std::size_t nbins);

  // Into the current frame.
  void add(double value);
  void add(std::span<const double> values);
  // Closes the current frame: its counts join the accumulated ones and the
  // next add() starts a new frame.
  void end_frame();
  void reset();

  double lo() const { return lo_; }
  double hi() const { return hi_; }
  std::size_t nbins() const { return frame_.bins.size(); }
  double bin_width() const { return width_; }
  std::vector<double> centers() const;

  const BinCounts& frame_counts() const { return frame_; }  // the open frame
  const BinCounts& counts() const { return total_; }        // all closed frames
  std::size_t frames() const { return frames_; }

  // Accumulated counts as a probability density over [lo, hi): sum of
  // density * bin_width() is 1. Under- and overflow are left out of the
  // normalisation (see counts() for them); all zeros when no value fell in range.
  std::vector<double> density() const;

  // Position of the highest accumulated bin among those whose centres lie in
  // [lo, hi] -- phi_pmax is highest_peak(0.3, 1) -- refined by the vertex of
  // the parabola through that bin and its two neighbours, provided it is a
  // local maximum with a neighbour on each side (the vertex then stays within
  // the bin). Ties go to the lowest bin. Empty when those bins hold no counts,
  // or when the highest sits on an edge of [lo, hi] that the bin beyond it
  // outdoes (the tail of a peak outside: a pure gas has no dense mode).
  std::optional<double> highest_peak(double lo, double hi) const;

 private:
  double lo_, hi_, width_;
  BinCounts frame_, total_;
  std::size_t frames_ = 0;
};

}  // namespace granvdw
