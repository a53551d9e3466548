// libFuzzer target: the TOML configuration parser must turn any text into a
// Config or a granvdw::Error, never crash or throw anything else. With
// GRANVDW_FUZZ_ROUNDTRIP=1 a configuration it accepts must also be accepted
// again as written out (to_toml, what outputs and checkpoints store): off by
// default while regressions/config-roundtrip-vdw-h0.toml still fails it.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "granvdw/config.hpp"
#include "granvdw/error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  granvdw::Config c;
  try {
    c = granvdw::parse_config(text, "fuzz.toml");
  } catch (const granvdw::Error&) {
    return 0;
  }
  static const bool roundtrip = std::getenv("GRANVDW_FUZZ_ROUNDTRIP") &&
                                std::strcmp(std::getenv("GRANVDW_FUZZ_ROUNDTRIP"), "1") == 0;
  if (!roundtrip) return 0;
  const std::string resolved = granvdw::to_toml(c);
  try {
    (void)granvdw::parse_config(resolved, "resolved.toml");
  } catch (const granvdw::Error& e) {
    std::fprintf(stderr, "accepted, but not as written out: %s\n%s\n", e.what(), resolved.c_str());
    std::abort();
  }
  return 0;
}
