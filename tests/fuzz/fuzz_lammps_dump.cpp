// libFuzzer target: the input bytes are a LAMMPS text dump (gzip too: zlib
// reads either), opened by content as the analyzer opens it and read
// through: every frame's positions, box and velocities. Only granvdw::Error
// may come out. Seeds: corpus-lammps/ (the dumps lmp wrote for the tests).
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "granvdw/error.hpp"
#include "granvdw/trajectory_reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string path = "/tmp/granvdw-fuzz-dump-" + std::to_string(::getpid()) + ".dump";
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) return 0;
  std::fwrite(data, 1, size, f);
  std::fclose(f);
  // Both unit paths: reduced (scaled by --diameter) and a given unit.
  for (const bool reduced : {true, false}) {
    granvdw::ReaderOptions options;
    options.diameter = 70e-6;
    if (!reduced) options.length_unit = "um";
    try {
      const auto r = granvdw::open_trajectory(path, options);
      std::vector<double> x, y, z;
      for (std::size_t k = 0; k < r->n_frames(); ++k) {
        (void)r->step(k);
        (void)r->time(k);
        try {
          (void)r->box(k);
          r->positions(k, x, y, z);
          if (x.size() != r->n_particles()) throw std::logic_error("frame of the wrong size");
          if (r->has_velocities()) r->velocities(k, x, y, z);
        } catch (const granvdw::Error&) {
        }
      }
      (void)r->diameter();
    } catch (const granvdw::Error&) {
    }
  }
  std::remove(path.c_str());
  return 0;
}
