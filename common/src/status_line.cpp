#include "granvdw/status_line.hpp"

#include <unistd.h>

#include <cstdio>

namespace granvdw {

StatusLine::StatusLine(bool enabled, std::chrono::milliseconds interval, std::chrono::milliseconds log_interval)
    : terminal_(isatty(STDERR_FILENO) != 0), start_(Clock::now()), last_(start_) {
  enabled_ = enabled && (terminal_ || log_interval.count() > 0);
  interval_ = terminal_ ? interval : log_interval;
}

double StatusLine::elapsed() const { return std::chrono::duration<double>(Clock::now() - start_).count(); }

bool StatusLine::due(bool force) {
  if (!enabled_) return false;
  const auto now = Clock::now();
  if (!force && now - last_ < interval_) return false;
  last_ = now;
  return true;
}

void StatusLine::show(const std::string& text) {
  if (!terminal_) {
    std::fprintf(stderr, "progress: %s\n", text.c_str());
    std::fflush(stderr);
    return;
  }
  std::fprintf(stderr, "\r%s   ", text.c_str());
  std::fflush(stderr);
  shown_ = true;
}

void StatusLine::finish() {
  if (shown_) std::fprintf(stderr, "\n");
  shown_ = false;
}

std::string StatusLine::hms(double seconds) {
  const long s = seconds > 0 ? static_cast<long>(seconds) : 0;
  char buf[32];
  std::snprintf(buf, sizeof buf, "%ld:%02ld:%02ld", s / 3600, (s / 60) % 60, s % 60);
  return buf;
}

}  // namespace granvdw
