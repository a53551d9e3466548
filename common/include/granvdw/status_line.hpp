#pragma once
// Progress on stderr, the mechanics behind the simulator's and the
// analyzer's reports: on a terminal one self-overwriting line at most once
// per interval; otherwise (a log file, a SLURM job) a plain line at most once
// per log interval, none when that is zero (tests and pipes stay clean).
#include <chrono>
#include <string>

namespace granvdw {

class StatusLine {
 public:
  StatusLine(bool enabled, std::chrono::milliseconds interval,
             std::chrono::milliseconds log_interval = std::chrono::milliseconds(0));
  StatusLine(const StatusLine&) = delete;
  StatusLine& operator=(const StatusLine&) = delete;
  ~StatusLine() { finish(); }  // so that an error message starts on a line of its own

  // True when a new line should be shown (enabled and the interval passed,
  // or `force`); restarts the interval.
  bool due(bool force = false);
  void show(const std::string& text);
  void finish();           // ends the line if one was shown
  double elapsed() const;  // seconds since construction
  static std::string hms(double seconds);

 private:
  using Clock = std::chrono::steady_clock;
  bool enabled_, terminal_, shown_ = false;
  std::chrono::milliseconds interval_;
  Clock::time_point start_, last_;
};

}  // namespace granvdw
