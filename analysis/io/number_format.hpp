#pragma once
// Numbers as text for the CSV, XYZ and JSON outputs: the shortest decimal
// that reads back as the same double, so that a text table loses nothing
// (the Voronoi volumes of a frame still sum to the slab volume to 1e-15).
#include <charconv>
#include <cstdint>
#include <string>

namespace granvdw::io {

inline void append_real(std::string& out, double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, r.ptr);
}

inline void append_integer(std::string& out, std::int64_t v) {
  char buf[24];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, r.ptr);
}

}  // namespace granvdw::io
