#pragma once
// Initial states (docs/model.md 4): random gas, crystal slab plus gas, or a
// frame of any H5MD file. All start at t = 0 with the bottom wall at z = 0.
#include <random>
#include <string>

#include "granvdw/config.hpp"
#include "granvdw/params.hpp"
#include "state.hpp"

namespace granvdw {

struct InitialState {
  State state;
  std::string rng_state;  // the generator after initialisation, for checkpoints
  std::string description;
};

InitialState make_initial_state(const Config& c, const Params& p);

// Building blocks, exposed for tests.
// Places particles [first, first+n) uniformly in x in [x0, x1) and between
// the walls, overlapping neither each other nor particles [0, first).
void place_random(State& s, std::size_t first, std::size_t n, double x0, double x1, const Params& p,
                  std::mt19937_64& rng);
// Close-packed layers parallel to the walls (ABC: fcc, AB: hcp), filling
// x from 0 until `count` particles are placed; returns the x extent used.
double place_crystal(State& s, std::size_t count, Lattice lattice, const Params& p);
void random_velocities(State& s, double speed, std::mt19937_64& rng);

}  // namespace granvdw
