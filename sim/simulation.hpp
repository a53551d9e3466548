#pragma once
// One run's dynamics: leapfrog form of position Verlet with the predicted
// full-step velocity in the dashpots (docs/model.md 3), the vibrating walls and
// the Verlet list. Output and bookkeeping live elsewhere (run.hpp).
#include <array>
#include <cstdint>
#include <utility>
#include <vector>

#include "drive.hpp"
#include "forces.hpp"
#include "granvdw/config.hpp"
#include "granvdw/params.hpp"
#include "state.hpp"
#include "thermo.hpp"
#include "verlet_list.hpp"

namespace granvdw {

class Simulation {
 public:
  Simulation(const Config& config, State initial);

  // One step n -> n+1 is compute() then move(). Between the two, state()
  // still holds r^n and, if compute was asked to measure, thermo() and
  // frame_by_id() describe step n: the moment to write output.
  void compute(bool measure);
  void move();
  // compute() and move() in one go; without measuring, the force gather and
  // the move share one pass over the particles.
  void advance(bool measure = false);

  const Params& params() const { return p_; }
  // Internal (cell) order; state_by_id() gives particles in original order.
  const State& state() const { return s_; }
  State state_by_id() const;
  // Positions r^n and velocities v^n of a measured step, in id order.
  std::array<std::vector<double>, 6> frame_by_id() const;
  std::int64_t step() const { return s_.step; }
  double time() const { return static_cast<double>(s_.step) * p_.run.dt; }
  Box box() const;  // walls at the current step
  Walls walls() const;  // walls and their velocity at the current step
  // The force kernel's outputs of the last compute(): forces on each
  // particle (ForceBuffers::sums), powers; for checks against a reference.
  const ForceBuffers& forces() const { return f_; }
  double gravity(double t) const;
  const Thermo& thermo() const { return thermo_; }
  // Which chunks take the kernels for dense chunks (ForceBuffers); results
  // do not depend on it.
  void set_dense_kernels(double dense_share, double row_sum_terms) {
    f_.dense_share = dense_share;
    f_.row_sum_terms = row_sum_terms;
  }
  // Which lists take the fused sweep (VerletList::sweeps); it rounds the
  // force sums otherwise, the same for any thread count.
  void set_sweep_share(double share) { verlet_.set_sweep_share(share); }
  // Resuming: the Verlet list of the checkpointed run, from its reference positions.
  void restore_list(std::vector<double> x, std::vector<double> y, std::vector<double> z) {
    verlet_.build_from(std::move(x), std::move(y), std::move(z), box());
  }
  const VerletList& verlet() const { return verlet_; }

 private:
  void update_list(const Walls& w);
  void finish_step(bool stale);
  void sweep_step(const Walls& w);
  Params p_;
  ForceField ff_;
  Drive drive_;
  State s_;
  VerletList verlet_;
  ForceBuffers f_;
  bool check_list_ = true;  // full displacement check before the next step
  bool stale_list_ = false;  // move() saw a particle go beyond skin/2
  std::array<std::vector<double>, 3> u_;  // v^n of a measured step
  Thermo thermo_;
};

}  // namespace granvdw
