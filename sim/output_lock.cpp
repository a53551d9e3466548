#include "output_lock.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>

#include "granvdw/error.hpp"

namespace granvdw {
namespace {

struct flock whole_file(short type) {
  struct flock l {};
  l.l_type = type;
  l.l_whence = SEEK_SET;
  return l;
}

}  // namespace

OutputLock::OutputLock(const std::string& trajectory) : path_(trajectory + ".lock") {
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(trajectory).parent_path();
  if (!dir.empty() && !fs::is_directory(dir)) fail(trajectory, "directory " + dir.string() + " does not exist");
  if (fs::is_directory(trajectory)) fail(trajectory, "is a directory, not a trajectory file");
  for (int attempt = 0; attempt < 10; ++attempt) {
    const int fd = ::open(path_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd < 0) fail(trajectory, "cannot create the lock file " + path_ + ": " + std::strerror(errno));
    struct flock l = whole_file(F_WRLCK);
    if (::fcntl(fd, F_SETLK, &l) != 0) {
      const int err = errno;
      struct flock q = whole_file(F_WRLCK);
      const bool got = ::fcntl(fd, F_GETLK, &q) == 0 && q.l_type != F_UNLCK;
      ::close(fd);
      if (err == EACCES || err == EAGAIN)
        fail(trajectory, "is being written by another granvdw-sim" +
                             (got ? " (pid " + std::to_string(q.l_pid) + ")" : std::string()) + "; not touched");
      fail(trajectory, "cannot lock " + path_ + ": " + std::strerror(err));
    }
    // The previous holder may have removed the file between our open and
    // our lock: then we hold a lock on a name nobody sees. Retry.
    struct stat opened {}, named {};
    if (::fstat(fd, &opened) == 0 && ::stat(path_.c_str(), &named) == 0 && opened.st_ino == named.st_ino &&
        opened.st_dev == named.st_dev) {
      const std::string pid = std::to_string(::getpid()) + "\n";
      if (::ftruncate(fd, 0) != 0 || ::write(fd, pid.data(), pid.size()) < 0) {
        // only informative; the lock is what counts
      }
      fd_ = fd;
      return;
    }
    ::close(fd);
  }
  fail(trajectory, "cannot lock " + path_ + ": it keeps being replaced");
}

OutputLock::~OutputLock() {
  if (fd_ < 0) return;
  ::unlink(path_.c_str());
  ::close(fd_);
}

}  // namespace granvdw
