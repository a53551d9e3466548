#pragma once
// The most OpenMP threads granvdw asks for: kMaxThreads, and at most
// kThreadsPerCore per core; beyond that OpenMP spends its time creating
// threads, or fails to (OMP_NUM_THREADS=1000000 ended both programs with a
// segmentation fault). --threads is checked against it (usage.hpp), the
// environment's OMP_NUM_THREADS capped to it at start, the Python module's
// threads= refused beyond it.
#include <omp.h>

#include <algorithm>
#include <string>
#include <thread>

#include "granvdw/log.hpp"

namespace granvdw {

constexpr long kMaxThreads = 4096, kThreadsPerCore = 64;

inline long max_threads() {
  const long cores = static_cast<long>(std::thread::hardware_concurrency());
  return cores > 0 ? std::min(kMaxThreads, kThreadsPerCore * cores) : kMaxThreads;
}

// OMP_NUM_THREADS beyond max_threads() is lowered to it, with a warning.
inline void cap_environment_threads() {
  const long asked = omp_get_max_threads(), limit = max_threads();
  if (asked <= limit) return;
  log::warn("OMP_NUM_THREADS asks for " + std::to_string(asked) + " threads, more than the " + std::to_string(limit) +
            " granvdw uses at most (" + std::to_string(kThreadsPerCore) + " per core, at most " +
            std::to_string(kMaxThreads) + "): using " + std::to_string(limit));
  omp_set_num_threads(static_cast<int>(limit));
}

}  // namespace granvdw
