#pragma once
// The comment line of one extended-XYZ frame (the format of ASE and OVITO):
//   Lattice="lx 0 0 0 ly 0 0 0 lz" Origin="0 0 zlo"
//   Properties=species:S:1:pos:R:3:... pbc="T T F" key=value ...
// Lattice spans the periodic box and the gap between the walls; pbc marks z
// as bounded by them.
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

std::string extended_xyz_comment(const Box& box, const std::vector<XyzProperty>& properties,
                                 const std::vector<std::pair<std::string, std::string>>& info);

}  // namespace granvdw::io
