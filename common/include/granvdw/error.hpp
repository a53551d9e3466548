#pragma once
// One exception type for every user-facing failure: the message names the
// file, key or frame at fault so that main() only has to print it.
#include <stdexcept>
#include <string>

namespace granvdw {

class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// "where: what" -- where is a file, a config key or a dataset path.
[[noreturn]] inline void fail(const std::string& where, const std::string& what) {
  throw Error(where + ": " + what);
}

}  // namespace granvdw
