#pragma once
// Command-line usage shared by granvdw-sim and granvdw-analyze: validators
// whose messages stay one short line (CLI11's print 309-digit bounds), a
// --threads limit, and usage errors reported as one line with status 2.
// Header-only: the library itself does not link CLI11.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <thread>

#include "granvdw/thread_limit.hpp"

namespace granvdw::usage {

// Exit status of a usage error; bad input (files, values) gives 1.
constexpr int kExitStatus = 2;

// --threads may ask for at most max_threads() (thread_limit.hpp).
using granvdw::kMaxThreads;
using granvdw::kThreadsPerCore;
using granvdw::max_threads;

// A number v with lo < v (or lo <= v) and v <= hi; `what` completes
// "must be ...", e.g. "a positive number".
inline CLI::Validator number_in(double lo, double hi, bool open_below, const std::string& what,
                                const std::string& help_name) {
  return CLI::Validator(
      [=](std::string& text) -> std::string {
        double v = 0;
        if (!CLI::detail::lexical_cast(text, v) || std::isnan(v)) return "\"" + text + "\" is not a number";
        if ((open_below ? v > lo : v >= lo) && v <= hi) return {};
        return text + " is out of range: must be " + what;
      },
      help_name);
}

inline CLI::Validator positive() {
  return number_in(0, std::numeric_limits<double>::max(), true, "a positive number", "POSITIVE");
}
inline CLI::Validator non_negative() {
  return number_in(0, std::numeric_limits<double>::max(), false, "a number >= 0", "NONNEGATIVE");
}
inline CLI::Validator between(double lo, double hi) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "in [%g, %g]", lo, hi);
  return number_in(lo, hi, false, buf, "[" + std::string(buf + 3) + "]");
}

inline CLI::Validator non_empty() {
  return CLI::Validator([](std::string& text) { return text.empty() ? std::string("must not be empty") : ""; }, "");
}

inline CLI::Validator thread_count() {
  const long limit = max_threads();
  return CLI::Validator(
      [limit](std::string& text) -> std::string {
        long long v = 0;
        if (!CLI::detail::lexical_cast(text, v)) return "\"" + text + "\" is not a whole number of threads";
        if (v >= 1 && v <= limit) return {};
        return text + " is out of range: must be 1 to " + std::to_string(limit) + " (" +
               std::to_string(kThreadsPerCore) + " per core, at most " + std::to_string(kMaxThreads) + ")";
      },
      "1.." + std::to_string(limit));
}

// What main() returns for a CLI11 parse error: --help and --version print
// as CLI11 does (status 0); anything else is one line on stderr, status 2.
inline int exit_for(const CLI::App& app, const CLI::ParseError& e, const char* program) {
  if (e.get_exit_code() == static_cast<int>(CLI::ExitCodes::Success)) return app.exit(e);
  std::string message = e.what();
  std::replace(message.begin(), message.end(), '\n', ' ');
  std::fprintf(stderr, "error: %s (usage: %s --help)\n", message.c_str(), program);
  return kExitStatus;
}

}  // namespace granvdw::usage
