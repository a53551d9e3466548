#include "guard.hpp"

#include <cmath>
#include <cstdio>

#include "checkpoint.hpp"

namespace granvdw {

std::optional<std::string> non_finite_particle(const State& s) {
  const std::vector<double>* fields[] = {&s.x, &s.y, &s.z, &s.vx, &s.vy, &s.vz};
  const char* names[] = {"x", "y", "z", "vx", "vy", "vz"};
  for (std::size_t f = 0; f < 6; ++f)
    for (std::size_t k = 0; k < s.size(); ++k)
      if (!std::isfinite((*fields[f])[k]))
        return "particle " + std::to_string(s.id[k]) + " has a non-finite " + names[f];
  return std::nullopt;
}

std::optional<std::string> find_fault(const Simulation& sim) {
  if (auto bad = non_finite_particle(sim.state())) return bad;
  const Thermo& t = sim.thermo();
  if (std::isfinite(t.max_overlap) && t.max_overlap <= kMaxOverlap) return std::nullopt;
  // Rare: find who, through the same list the measurement used.
  const State& s = sim.state();
  const Box box = sim.box();
  const double d = sim.params().particles.d, r = 0.5 * d;
  const NeighborList& nl = sim.verlet().pairs();
  double worst = -1;
  std::string who;
  for (std::size_t i = 0; i < s.size(); ++i) {
    for (const std::uint32_t j : nl.of(i)) {
      double dx = s.x[j] - s.x[i], dy = s.y[j] - s.y[i];
      const double dz = s.z[j] - s.z[i];
      box.minimum_image(dx, dy);
      const double ov = d - std::sqrt(dx * dx + dy * dy + dz * dz);
      if (ov > worst) {
        worst = ov;
        who = "particles " + std::to_string(s.id[i]) + " and " + std::to_string(s.id[j]) + " overlap";
      }
    }
    for (const double ov : {r - (s.z[i] - box.zlo), r - (box.zhi - s.z[i])})
      if (ov > worst) {
        worst = ov;
        who = "particle " + std::to_string(s.id[i]) + " overlaps a wall";
      }
  }
  char buf[200];
  std::snprintf(buf, sizeof buf,
                " by %.3g d, beyond the %.2g d no physical state of the model reaches (time step too long for the "
                "speeds, or a far too soft contact)",
                worst / d, kMaxOverlap);
  return who + buf;
}

}  // namespace granvdw
