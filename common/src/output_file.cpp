#include "granvdw/output_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <system_error>
#include <utility>
#include <vector>

#include "granvdw/error.hpp"

namespace granvdw::io {
namespace {

namespace fs = std::filesystem;

std::vector<std::string>& inputs() {
  static std::vector<std::string> paths;
  return paths;
}

// Temporaries a signal handler may remove: fixed slots of C strings, so the
// handler touches no allocator. A command has far fewer outputs at once.
constexpr std::size_t kSlots = 256, kPathMax = 4096;
std::array<std::array<char, kPathMax>, kSlots> g_temp_paths;
std::array<std::atomic<bool>, kSlots> g_temp_used{};

int remember_temp(const std::string& path) {
  if (path.size() >= kPathMax) return -1;
  for (std::size_t i = 0; i < kSlots; ++i) {
    bool expected = false;
    if (g_temp_used[i].compare_exchange_strong(expected, true)) {
      std::memcpy(g_temp_paths[i].data(), path.c_str(), path.size() + 1);
      return static_cast<int>(i);
    }
  }
  return -1;
}
void forget_temp(int slot) {
  if (slot >= 0) g_temp_used[static_cast<std::size_t>(slot)] = false;
}

extern "C" void remove_temps_and_die(int sig) {
  for (std::size_t i = 0; i < kSlots; ++i)
    if (g_temp_used[i]) ::unlink(g_temp_paths[i].data());
  std::signal(sig, SIG_DFL);
  std::raise(sig);
}

// The open transaction: finished temporaries waiting to be renamed, and the
// targets of every output opened under it.
struct Pending {
  std::string temp, final, path;
  int slot = -1;
};
struct Batch {
  std::vector<Pending> finished;
  std::vector<std::string> targets;
};
Batch* g_batch = nullptr;

void rename_over(const Pending& p) {
  refuse_input_as_output(p.path);  // an input may have appeared under this name meanwhile
  if (std::rename(p.temp.c_str(), p.final.c_str()) != 0)
    fail(p.path, std::string("cannot replace with the finished output: ") + std::strerror(errno));
}

}  // namespace

Transaction::Transaction() {
  if (g_batch) fail("output", "a command's outputs are already in a transaction");
  g_batch = new Batch;
}

Transaction::~Transaction() {
  if (!g_batch) return;
  for (const Pending& p : g_batch->finished) {
    ::unlink(p.temp.c_str());
    forget_temp(p.slot);
  }
  delete g_batch;
  g_batch = nullptr;
}

void Transaction::commit() {
  if (!g_batch) return;
  Batch* b = g_batch;
  for (std::size_t i = 0; i < b->finished.size(); ++i) {
    rename_over(b->finished[i]);
    forget_temp(b->finished[i].slot);
    b->finished[i].temp.clear();
  }
  b->finished.clear();
  delete b;
  g_batch = nullptr;
}

void install_signal_cleanup() {
  std::signal(SIGINT, remove_temps_and_die);
  std::signal(SIGTERM, remove_temps_and_die);
}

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
  if (g_batch) {
    const std::string key = fs::weakly_canonical(target, ec).string();
    for (const std::string& other : g_batch->targets)
      if (other == key)
        fail(path_, "is also another output of this command (" + other + "); give each output its own path");
    g_batch->targets.push_back(key);
  }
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
  slot_ = remember_temp(temp_);
}

OutputFile::~OutputFile() {
  if (fd_ >= 0) ::close(fd_);
  if (!committed_ && !direct_ && !temp_.empty()) ::unlink(temp_.c_str());
  if (!committed_) forget_temp(slot_);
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
  const Pending p{temp_, final_, path_, slot_};
  if (g_batch) {
    g_batch->finished.push_back(p);  // renamed with the others (Transaction::commit)
  } else {
    rename_over(p);
    forget_temp(slot_);
  }
  committed_ = true;
}

}  // namespace granvdw::io
