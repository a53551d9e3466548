#include "granvdw/output_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <system_error>
#include <vector>

#include "granvdw/error.hpp"

namespace granvdw::io {
namespace {

namespace fs = std::filesystem;

std::vector<std::string>& inputs() {
  static std::vector<std::string> paths;
  return paths;
}

}  // namespace

void protect_input(const std::string& path) { inputs().push_back(path); }

void write_stdout(const std::string& text) {
  errno = 0;
  if (std::fwrite(text.data(), 1, text.size(), stdout) != text.size() || std::fflush(stdout) != 0) {
    const std::string reason = errno ? std::strerror(errno) : "write error";
    std::clearerr(stdout);
    fail("standard output", "the report was not written: " + reason);
  }
}

void check_stdout() {
  errno = 0;
  if (std::fflush(stdout) != 0 || std::ferror(stdout)) {
    const std::string reason = errno ? std::strerror(errno) : "write error";
    std::clearerr(stdout);
    fail("standard output", "the report was not written: " + reason);
  }
}

void refuse_input_as_output(const std::string& output) {
  for (const std::string& in : inputs()) {
    std::error_code ec;
    if (fs::equivalent(output, in, ec))
      fail(output, "is the input " + in + " of this command; refusing to overwrite it (choose another output path)");
  }
}

OutputFile::OutputFile(std::string path) : path_(std::move(path)) {
  refuse_input_as_output(path_);
  std::error_code ec;
  if (fs::is_directory(path_, ec)) fail(path_, "cannot create: it is a directory");
  // A device or pipe (-o /dev/stdout) is written as it is: renaming over it
  // would replace it.
  const fs::file_status st = fs::status(path_, ec);
  if (!ec && fs::exists(st) && !fs::is_regular_file(st)) {
    fd_ = ::open(path_.c_str(), O_WRONLY | O_CLOEXEC);
    if (fd_ < 0) fail(path_, std::string("cannot open: ") + std::strerror(errno));
    temp_ = path_;
    direct_ = true;
    return;
  }
  // Through a link (-o /dev/stdout into a file, or a link the user keeps)
  // the file it points at is replaced, not the link.
  fs::path target(path_);
  if (fs::is_symlink(target, ec)) {
    const fs::path real = fs::canonical(target, ec);
    if (!ec) target = real;
  }
  final_ = target.string();
  const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
  if (!fs::is_directory(dir, ec)) fail(path_, "cannot create: no directory " + dir.string());
  // Same directory, so that the rename is atomic; mode 0666 less the umask,
  // as for any new file.
  for (int attempt = 0; fd_ < 0; ++attempt) {
    std::string name(".");
    name += target.filename().string();
    name += ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(attempt);
    temp_ = (dir / name).string();
    fd_ = ::open(temp_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd_ < 0 && (errno != EEXIST || attempt > 100)) {
      const std::string reason = std::strerror(errno);
      temp_.clear();
      fail(path_, "cannot create: " + reason);
    }
  }
}

OutputFile::~OutputFile() {
  if (fd_ >= 0) ::close(fd_);
  if (!committed_ && !direct_ && !temp_.empty()) ::unlink(temp_.c_str());
}

std::FILE* OutputFile::open_stream() {
  if (fd_ < 0) fail(path_, "output already opened");
  std::FILE* f = ::fdopen(fd_, "w");
  if (!f) fail(path_, std::string("cannot write: ") + std::strerror(errno));
  fd_ = -1;  // the stream owns it now
  return f;
}

void OutputFile::commit() {
  if (committed_) return;
  if (fd_ >= 0) {
    ::close(fd_);
    fd_ = -1;
  }
  if (direct_) {
    committed_ = true;
    return;
  }
  refuse_input_as_output(path_);  // an input may have appeared under this name meanwhile
  if (std::rename(temp_.c_str(), final_.c_str()) != 0)
    fail(path_, std::string("cannot replace with the finished output: ") + std::strerror(errno));
  committed_ = true;
}

}  // namespace granvdw::io
