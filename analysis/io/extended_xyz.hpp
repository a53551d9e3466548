#pragma once
// The comment line of one extended-XYZ frame (the format of ASE and OVITO):
//   Lattice="lx 0 0 0 ly 0 0 0 lz" Origin="0 0 zlo"
//   Properties=species:S:1:pos:R:3:... pbc="T T F" key=value ...
// Lattice spans the periodic box and the gap between the walls, Origin puts
// its corner at the bottom wall (OVITO reads it; ASE keeps it in info); pbc
// marks z as bounded by the walls. The species column holds the neutral
// "X" (ASE's dummy element), so no reader takes the particles for atoms.
#include <string>
#include <utility>
#include <vector>

#include "granvdw/box.hpp"

namespace granvdw::io {

struct XyzProperty {
  std::string name;
  char type;  // 'S' string, 'R' real, 'I' integer, 'L' logical
  int width = 1;
};

inline constexpr const char* kXyzSpecies = "X";

// A column name no reader takes for one of its own: ASE maps Z to atomic
// numbers, pos, species and charge to its arrays, OVITO Z and type to the
// particle type; these get a longer name (Z -> coordination).
std::string xyz_name(const std::string& name);

std::string extended_xyz_comment(const Box& box, const std::vector<XyzProperty>& properties,
                                 const std::vector<std::pair<std::string, std::string>>& info);

}  // namespace granvdw::io
