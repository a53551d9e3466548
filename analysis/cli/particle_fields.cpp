#include "particle_fields.hpp"

namespace granvdw {

std::span<const ParticleField> particle_fields() {
  using F = const Frame&;
  using A = const FrameAnalysis&;
  using I = std::size_t;
  static const ParticleField fields[] = {
      {"x", "m", "position along x, wrapped into [0, lx)", false, [](F f, A, I i) { return f.x[i]; }},
      {"y", "m", "position along y, wrapped into [0, ly)", false, [](F f, A, I i) { return f.y[i]; }},
      {"z", "m", "position along z (lab frame; the walls are at zlo, zhi of the frame)", false,
       [](F f, A, I i) { return f.z[i]; }},
      {"Z", "1", "coordination number: neighbours closer than r_c", true,
       [](F, A a, I i) { return double(a.coordination()[i]); }},
      {"q4", "1", "Steinhardt q_4", false, [](F, A a, I i) { return a.order().ql(4)[i]; }},
      {"q6", "1", "Steinhardt q_6", false, [](F, A a, I i) { return a.order().ql(6)[i]; }},
      {"w4", "1", "Steinhardt w_4 hat", false, [](F, A a, I i) { return a.order().wl(4)[i]; }},
      {"w6", "1", "Steinhardt w_6 hat", false, [](F, A a, I i) { return a.order().wl(6)[i]; }},
      {"q4bar", "1", "Lechner-Dellago averaged q_4", false, [](F, A a, I i) { return a.order().qlbar(4)[i]; }},
      {"q6bar", "1", "Lechner-Dellago averaged q_6", false, [](F, A a, I i) { return a.order().qlbar(6)[i]; }},
      {"xi", "1", "connection number: neighbours with d_6 > d_c", true,
       [](F, A a, I i) { return double(a.connection().xi()[i]); }},
      {"solid", "1", "1 when solid-like (xi >= xi_min), else 0", true,
       [](F, A a, I i) { return double(a.connection().solid()[i]); }},
      {"cluster", "1", "solid cluster id, 0 the largest; -1 when not solid-like", true,
       [](F, A a, I i) { return double(a.clusters().ids()[i]); }},
      {"volume", "m3", "Voronoi cell volume (periodic in x, y; clipped by the walls)", false,
       [](F, A a, I i) { return a.voronoi().volume()[i]; }},
      {"phi_loc", "1", "local filling fraction (pi/6) d^3 / volume", false,
       [](F, A a, I i) { return a.voronoi().phi_loc()[i]; }},
  };
  return fields;
}

}  // namespace granvdw
