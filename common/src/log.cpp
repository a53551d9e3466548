#include "granvdw/log.hpp"

#include <atomic>
#include <cstdio>
#include <mutex>

namespace granvdw::log {
namespace {
std::atomic<bool> g_quiet{false}, g_collect{false};
std::mutex g_mutex;
std::vector<std::string> g_kept;
}  // namespace

void set_quiet(bool q) { g_quiet = q; }
bool quiet() { return g_quiet; }
void info(const std::string& msg) {
  if (!g_quiet) std::fprintf(stderr, "%s\n", msg.c_str());
}
void warn(const std::string& msg) {
  if (!g_collect) {
    std::fprintf(stderr, "warning: %s\n", msg.c_str());
    return;
  }
  const std::lock_guard<std::mutex> lock(g_mutex);
  g_kept.push_back(msg);
}

void collect_warnings() { g_collect = true; }

std::vector<std::string> take_warnings() {
  const std::lock_guard<std::mutex> lock(g_mutex);
  std::vector<std::string> out;
  out.swap(g_kept);
  return out;
}

}  // namespace granvdw::log
