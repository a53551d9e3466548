#pragma once
// The per-particle values of one analysed frame, in the column order of the
// particles CSV (after frame, id) and the extended XYZ export: x, y, z, Z,
// q4, q6, w4, w6, q4bar, q6bar, xi, solid, cluster, volume, phi_loc.
#include <cstddef>
#include <span>

#include "frame.hpp"
#include "pipeline.hpp"

namespace granvdw {

struct ParticleField {
  const char* name;
  const char* unit;  // "1" when dimensionless
  const char* description;
  bool integer;  // Z, xi, solid, cluster
  double (*value)(const Frame& frame, const FrameAnalysis& analysis, std::size_t i);
};

std::span<const ParticleField> particle_fields();

}  // namespace granvdw
