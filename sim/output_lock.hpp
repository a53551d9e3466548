#pragma once
// One granvdw-sim per output: RUN.h5.lock, holding the writer's pid under a
// POSIX record lock for the run's lifetime. The lock is taken before the
// trajectory or its checkpoint is read or written, so a second run on the same
// -o (with --force or --resume too) stops without touching either. The kernel
// drops the lock when the process dies; a file left by a killed run is stale
// and simply reused.
#include <string>

namespace granvdw {

class OutputLock {
 public:
  // Throws "RUN.h5: is being written by another granvdw-sim (pid N)", or why
  // the lock file cannot be made (missing or read-only directory).
  explicit OutputLock(const std::string& trajectory);
  OutputLock(const OutputLock&) = delete;
  OutputLock& operator=(const OutputLock&) = delete;
  ~OutputLock();  // removes the lock file

 private:
  std::string path_;
  int fd_ = -1;
};

}  // namespace granvdw
