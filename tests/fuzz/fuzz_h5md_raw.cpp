// libFuzzer target, raw mode: the input bytes are the file. Finds the
// reader's faults only while libhdf5 itself survives the corrupt metadata
// (see tests/fuzz/README.md); fuzz_h5md_reader is the structure-aware one.
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <string>

#include "reader_checks.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string path = "/tmp/granvdw-fuzz-raw-" + std::to_string(::getpid()) + ".h5";
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) return 0;
  std::fwrite(data, 1, size, f);
  std::fclose(f);
  granvdw::fuzz::read_everything(path);
  std::remove(path.c_str());
  return 0;
}
