#pragma once
// Verlet list: each pair within r_cut + skin once (row i holds j > i), and
// for every particle the force terms it sums, so that forces can be computed
// once per pair and still gathered per particle in a fixed order
// (bit-identical for any thread count). Rebuilt once a particle
// has moved more than skin/2 since the last build; the reference positions
// are part of the exact state, so a resumed run gets the same list.
#include <limits>
#include <vector>

#include "cell_order.hpp"
#include "granvdw/neighbor_list.hpp"
#include "state.hpp"

namespace granvdw {

// Heights beyond which the walls may act on a particle: a centre below low
// or above high may come within the contact range of a wall. By default
// everywhere.
struct WallReach {
  double low = std::numeric_limits<double>::infinity(), high = -std::numeric_limits<double>::infinity();
};

class VerletList {
 public:
  // Pairs closer than `touch` may be in contact (they get spring and
  // dashpot); r_cut is the force's range.
  VerletList(double r_cut, double skin, double touch, WallReach walls = {})
      : r_cut_(r_cut), skin_(skin), touch_(touch), walls_(walls) {}

  // No list yet, or some particle moved more than skin/2 since the build.
  bool needs_rebuild(const State& s, const Box& box) const;
  // Build from the state's positions, which `cells` describe in cell order.
  void build(const State& s, const Box& box, const CellOrder& cells);
  // Rebuild from stored reference positions (resume), in whatever order.
  void build_from(std::vector<double> x, std::vector<double> y, std::vector<double> z, const Box& box);
  // Squared displacement of particle i from its reference position.
  double displacement2(const State& s, const Box& box, std::size_t i) const {
    double dx = s.x[i] - rx_[i], dy = s.y[i] - ry_[i];
    const double dz = s.z[i] - rz_[i];
    box.minimum_image(dx, dy);
    return dx * dx + dy * dy + dz * dz;
  }
  double rebuild_distance2() const { return 0.25 * skin_ * skin_; }
  double reach() const { return r_cut_ + skin_; }  // the list's cut-off

  const NeighborList& pairs() const { return pairs_; }        // row i: partners j > i
  // First partner (row) of each pair slot: lets the force kernel run over
  // the slots as one flat, vectorisable loop instead of short rows.
  const std::vector<std::uint32_t>& owner() const { return owner_; }
  // Force terms, numbered for P pair slots and n particles: q < P is the
  // force of slot q on its first partner, P + i the walls' force on i. Row i
  // lists i's terms in summation order: its own slots, its walls (if they can
  // reach it before the next build, or the row would be empty; else they are
  // zero), its slots as second partner (ascending, negated). Each entry is a term number with
  // the flags below, so that one flat loop sums all rows without a branch
  // per row.
  static constexpr std::uint32_t kRowStart = 1u << 31, kNegate = 1u << 30, kTermBits = kNegate - 1;
  // Empty for a list that sweeps(): the fused sweep sums in its own order.
  const NeighborList& terms() const { return terms_; }
  // Whether the list is dense enough for the force kernel's fused sweep:
  // its touching slots at least sweep_share of all (a plug). Decided per
  // build; a new share applies to the list as it is.
  bool sweeps() const { return sweeps_; }
  void set_sweep_share(double share);
  // Row i: its slots whose pair may come closer than `touch` before the next
  // build (closer than touch + skin at the build), ascending. The force
  // kernel looks for contacts among these only: a quarter to a half of all
  // slots.
  const NeighborList& touching() const { return touching_; }
  const std::vector<std::uint32_t>& term_row() const { return term_row_; }  // whose row an entry is in
  const std::vector<std::uint32_t>& wall_rows() const { return wall_rows_; }  // rows with a wall term, ascending
  const std::vector<double>& ref_x() const { return rx_; }
  const std::vector<double>& ref_y() const { return ry_; }
  const std::vector<double>& ref_z() const { return rz_; }
  std::int64_t builds() const { return builds_; }

 private:
  double r_cut_, skin_, touch_;
  double sweep_share_ = 0.5;
  bool sweeps_ = false;
  WallReach walls_;
  std::vector<double> rx_, ry_, rz_;
  NeighborList pairs_, terms_, touching_;
  std::vector<std::uint32_t> owner_;
  std::vector<std::uint32_t> term_row_, wall_rows_;
  void build_rest(const Box& box);  // what follows from the pairs
  void build_terms(bool numbered);  // numbered: terms_ and term_row_ too, else wall_rows_ only
  void build_touching(const Box& box);
  bool dense() const;  // touching slots at least sweep_share_ of all
  std::int64_t builds_ = 0;
};

}  // namespace granvdw
