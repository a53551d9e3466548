#pragma once
// Perfect lattices for tests. Each generator takes the nearest-neighbour
// distance d and a number of conventional cells along x, y and z; the frame is
// periodic in x and y with whole cells (so the crystal is perfect across the
// boundary), its walls lie one d beyond the outermost layers, and its
// diameter is d (touching spheres). Cubic cells have their axes along x, y, z;
// hcp has its close-packed layers parallel to the walls.
#include <algorithm>
#include <array>
#include <cmath>
#include <initializer_list>

#include "frame.hpp"
#include "granvdw/neighbor_list.hpp"

namespace granvdw::lattice {

struct Cells {
  int nx = 1, ny = 1, nz = 1;
};

// Copies of a basis (fractions of the cell edges) in every cell.
inline Frame replicate(std::initializer_list<std::array<double, 3>> basis,
                       std::array<double, 3> edge, Cells n, double d) {
  Frame f;
  f.diameter = d;
  for (int iz = 0; iz < n.nz; ++iz)
    for (int iy = 0; iy < n.ny; ++iy)
      for (int ix = 0; ix < n.nx; ++ix)
        for (const auto& b : basis) {
          f.x.push_back((ix + b[0]) * edge[0]);
          f.y.push_back((iy + b[1]) * edge[1]);
          f.z.push_back((iz + b[2]) * edge[2]);
        }
  f.box.lx = n.nx * edge[0];
  f.box.ly = n.ny * edge[1];
  double top = 0;
  for (double z : f.z) top = std::max(top, z);
  f.box.zlo = -d;
  f.box.zhi = top + d;
  return f;
}

// The fcc sites of cells first[0] <= i < first[0] + n.nx (and likewise j, k
// along y, z), in units of the cell edge, one at the origin: visit(x, y, z)
// for each, i slowest, for tests that place, cut or jitter their own crystal.
template <class Visit>
void for_each_fcc_site(std::array<int, 3> first, Cells n, Visit&& visit) {
  constexpr double basis[4][3] = {{0, 0, 0}, {0.5, 0.5, 0}, {0.5, 0, 0.5}, {0, 0.5, 0.5}};
  for (int i = first[0]; i < first[0] + n.nx; ++i)
    for (int j = first[1]; j < first[1] + n.ny; ++j)
      for (int k = first[2]; k < first[2] + n.nz; ++k)
        for (const auto& b : basis) visit(i + b[0], j + b[1], k + b[2]);
}

// 4 particles per cubic cell of edge d sqrt 2; 12 neighbours at d.
inline Frame fcc(Cells n, double d) {
  const double a = d * std::sqrt(2.0);
  return replicate({{0, 0, 0}, {0.5, 0.5, 0}, {0.5, 0, 0.5}, {0, 0.5, 0.5}}, {a, a, a}, n, d);
}

// ABAB stacking along z; 4 particles per orthorhombic cell d x d sqrt 3 x
// 2 d sqrt(2/3) (two layers); 12 neighbours at d.
inline Frame hcp(Cells n, double d) {
  return replicate({{0, 0, 0}, {0.5, 0.5, 0}, {0.5, 1.0 / 6, 0.5}, {0, 2.0 / 3, 0.5}},
                   {d, d * std::sqrt(3.0), 2 * d * std::sqrt(2.0 / 3)}, n, d);
}

// 2 particles per cubic cell of edge 2 d / sqrt 3; 8 neighbours at d, 6 more
// at 2 d / sqrt 3 = 1.1547 d, then 12 at 1.633 d.
inline Frame bcc(Cells n, double d) {
  const double a = 2 * d / std::sqrt(3.0);
  return replicate({{0, 0, 0}, {0.5, 0.5, 0.5}}, {a, a, a}, n, d);
}

// 6 neighbours at d, 12 more at d sqrt 2.
inline Frame simple_cubic(Cells n, double d) {
  return replicate({{0, 0, 0}}, {d, d, d}, n, d);
}

// Particle 0 at the centre of a box of 8 d, the 12 vertices of a regular
// icosahedron at distance d from it (and 1.0515 d from each other).
inline Frame icosahedron(double d) {
  const double phi = (1 + std::sqrt(5.0)) / 2, s = d / std::sqrt(1 + phi * phi);
  Frame f;
  f.diameter = d;
  f.box.lx = f.box.ly = 8 * d;
  f.box.zlo = -4 * d;
  f.box.zhi = 4 * d;
  const auto add = [&](double x, double y, double z) {
    f.x.push_back(4 * d + x);
    f.y.push_back(4 * d + y);
    f.z.push_back(z);
  };
  add(0, 0, 0);
  for (double a : {-1.0, 1.0})
    for (double b : {-phi, phi}) {
      add(0, a * s, b * s);
      add(a * s, b * s, 0);
      add(b * s, 0, a * s);
    }
  return f;
}

}  // namespace granvdw::lattice

namespace granvdw {
// The shared neighbour list of a frame within rc (full list, as the analyzer uses it).
inline NeighborList neighbors(const Frame& f, double rc) {
  NeighborList nl;
  build_neighbor_list(f.x, f.y, f.z, f.box, rc, nl);
  return nl;
}
}  // namespace granvdw
