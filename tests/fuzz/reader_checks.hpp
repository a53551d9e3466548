#pragma once
// What both H5MD fuzz modes do with a file: open it with the reader and
// read everything the analyzer would. Only granvdw::Error may come out.
#include <string>
#include <vector>

#include "granvdw/error.hpp"
#include "granvdw/h5md_reader.hpp"

namespace granvdw::fuzz {

inline void read_everything(const std::string& path) {
  try {
    const H5mdReader r(path, "all", 70e-6);
    std::vector<double> x, y, z;
    for (std::size_t f = 0; f < r.n_frames(); ++f) {
      (void)r.step(f);
      (void)r.time(f);
      (void)r.box(f);
      try {
        r.positions(f, x, y, z);
      } catch (const Error&) {
      }
      if (r.has_velocities()) {
        try {
          r.velocities(f, x, y, z);
        } catch (const Error&) {
        }
      }
    }
    for (const char* name : {"kinetic_energy", "elastic_energy", "vdw_energy", "wall_position"})
      if (r.has_series(name)) {
        try {
          const Series s = r.series(name);
          if (s.value.size() != s.step.size() * static_cast<std::size_t>(s.width) || s.time.size() != s.step.size())
            throw std::logic_error("series of inconsistent lengths");
        } catch (const Error&) {
        }
      }
    (void)r.config_text();
    (void)r.diameter();
  } catch (const Error&) {
  }
}

}  // namespace granvdw::fuzz
