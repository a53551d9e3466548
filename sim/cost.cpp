#include "cost.hpp"

#include <algorithm>
#include <cstdio>

namespace granvdw {
namespace {

// Particle-steps per second of granvdw-sim on 2 threads (docs/performance.md,
// "current figures": gas16 and plug46 on the thesis box).
constexpr double kGasRate = 1.36e8, kPlugRate = 5.8e7;
constexpr double kSeriesBytes = 11 * 24;     // step, time, value of each thermo series
constexpr double kCheckpointBytes = 17 * 8;  // per particle: 17 float64 arrays

std::int64_t rows(std::int64_t first, std::int64_t last, std::int64_t every) {
  if (every <= 0 || last < first) return 0;
  return last / every - (first > 0 ? (first - 1) / every : -1);
}

std::string human_bytes(double b) {
  const char* units[] = {"B", "kB", "MB", "GB", "TB"};
  int u = 0;
  while (b >= 1000 && u < 4) {
    b /= 1000;
    ++u;
  }
  char buf[32];
  std::snprintf(buf, sizeof buf, b < 10 ? "%.1f %s" : "%.0f %s", b, units[u]);
  return buf;
}

std::string human_time(double s) {
  char buf[32];
  if (s < 120)
    std::snprintf(buf, sizeof buf, "%.0f s", s);
  else if (s < 7200)
    std::snprintf(buf, sizeof buf, "%.0f min", s / 60);
  else if (s < 3 * 86400)
    std::snprintf(buf, sizeof buf, "%.1f h", s / 3600);
  else
    std::snprintf(buf, sizeof buf, "%.1f days", s / 86400);
  return buf;
}

}  // namespace

RunCost run_cost(const Config& c, std::int64_t particles, std::int64_t first_step, int threads) {
  RunCost r;
  const auto& o = c.output;
  r.frames = rows(first_step, c.run.steps, o.snapshot_every);
  r.thermo_rows = rows(first_step, c.run.steps, o.thermo_every);
  const double n = static_cast<double>(particles);
  const double frame = n * 3 * (o.double_precision ? 8 : 4) * (o.velocities ? 2 : 1) + 16;
  r.bytes =
      static_cast<double>(r.frames) * frame + static_cast<double>(r.thermo_rows) * kSeriesBytes + n * kCheckpointBytes;
  const double work = n * static_cast<double>(std::max<std::int64_t>(0, c.run.steps - first_step));
  const double scale = std::clamp(threads, 1, 2) / 2.0;  // measured on 2 cores; more is not promised
  r.seconds_gas = work / (kGasRate * scale);
  r.seconds_plug = work / (kPlugRate * scale);
  return r;
}

std::string describe(const RunCost& cost, int threads) {
  char buf[400];
  std::snprintf(buf, sizeof buf,
                "  output              = %lld frames, %lld thermo rows: %s on disk\n"
                "  estimated time      = %s (homogeneous gas) to %s (dense plug) on %d thread%s at the rates of "
                "docs/performance.md\n",
                static_cast<long long>(cost.frames), static_cast<long long>(cost.thermo_rows),
                human_bytes(cost.bytes).c_str(), human_time(cost.seconds_gas).c_str(),
                human_time(cost.seconds_plug).c_str(), threads, threads == 1 ? "" : "s");
  return buf;
}

}  // namespace granvdw
