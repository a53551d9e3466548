// What the force kernels' expensive operations cost on this CPU, in cycles per
// instruction and per double lane: square root and division (throughput:
// independent chains; latency: one chain), and a gather of 4 or 8 doubles
// through 32-bit indices, in hardware or emulated as the compiler does (one
// load per lane and inserts). Cycles come from a chain of dependent integer
// adds (one cycle each), so no frequency needs to be known. Data stay in L1.
// Not a test: run build/bench/sim/bench_cpu_costs (docs/performance.md).
#include <immintrin.h>

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <numeric>
#include <random>
#include <vector>

// Keeps a value in a register so the compiler cannot fold the chain away.
// clang (clang-tidy's parser) rejects a vector in "+v"/"+x" without the
// target's features; a memory operand serves it the same.
#if defined(__clang__)
#define GRANVDW_KEEP(v) asm volatile("" : "+m"(v))
#define GRANVDW_KEEP_X(v) asm volatile("" : "+m"(v))
#else
#define GRANVDW_KEEP(v) asm volatile("" : "+v"(v))
#define GRANVDW_KEEP_X(v) asm volatile("" : "+x"(v))
#endif

namespace {

constexpr long kReps = 200000;  // ~1 ms a sample: short enough to fit between preemptions

template <class F>
double seconds(F&& f) {
  double best = 1e30;
  for (int k = 0; k < 300; ++k) {  // the fastest sample: a loaded machine preempts the others
    const auto t0 = std::chrono::steady_clock::now();
    f();
    best = std::min(best, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  return best;
}

double cycle_seconds() {
  std::uint64_t a = 1;
  const double s = seconds([&] {
    for (long r = 0; r < 8 * kReps; ++r) asm volatile("add $1, %0" : "+r"(a));
  });
  return s / (8.0 * kReps);
}

// The kernels below and the lambdas in them (which do not inherit a
// function's target attribute) are compiled for AVX-512; main runs them only
// where the CPU has it.
#pragma GCC push_options
#pragma GCC target("avx512f,avx2")

// One chain (latency) or kChains independent ones (throughput: more than the
// latency over the issue interval, so that the unit never waits).
constexpr int kChains = 12;

template <class V, class Op>
double chains(bool chain, V start, Op op) {
  V v[kChains];
  for (auto& x : v) x = start;
  const double s = seconds([&] {
    for (long r = 0; r < kReps; ++r) {
      if (chain) {
        v[0] = op(v[0]);
        GRANVDW_KEEP(v[0]);
      } else {
#pragma GCC unroll 12
        for (int c = 0; c < kChains; ++c) {
          v[c] = op(v[c]);
          GRANVDW_KEEP(v[c]);
        }
      }
    }
  });
  return s / (chain ? kReps : double(kChains) * kReps);
}

double sqrt_zmm(bool chain) {
  return chains(chain, _mm512_set1_pd(2.0), [](__m512d a) { return _mm512_sqrt_pd(a); });
}
double sqrt_ymm(bool chain) {
  return chains(chain, _mm256_set1_pd(2.0), [](__m256d a) { return _mm256_sqrt_pd(a); });
}
double div_zmm(bool chain) {
  return chains(chain, _mm512_set1_pd(3.0), [](__m512d a) { return _mm512_div_pd(_mm512_set1_pd(1.0000001), a); });
}
double div_ymm(bool chain) {
  return chains(chain, _mm256_set1_pd(3.0), [](__m256d a) { return _mm256_div_pd(_mm256_set1_pd(1.0000001), a); });
}

// Throughput of gathers from a 16 KiB table through random indices; the
// results are summed so that they are used.
constexpr std::size_t kTable = 2048, kIdx = 4096;

double gather_zmm(const double* t, const std::uint32_t* idx) {
  __m512d acc = _mm512_setzero_pd();
  const double s = seconds([&] {
    for (long r = 0; r < kReps / 8; ++r)
      for (std::size_t k = 0; k < 64; k += 8) {
        const __m256i v = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(idx + ((r * 64 + k) & (kIdx - 1))));
        acc = _mm512_add_pd(acc, _mm512_i32gather_pd(v, t, 8));
      }
  });
  GRANVDW_KEEP(acc);
  return s / kReps;
}

double gather_ymm(const double* t, const std::uint32_t* idx) {
  __m256d acc = _mm256_setzero_pd();
  const double s = seconds([&] {
    for (long r = 0; r < kReps / 8; ++r)
      for (std::size_t k = 0; k < 32; k += 4) {
        const __m128i v = _mm_loadu_si128(reinterpret_cast<const __m128i*>(idx + ((r * 32 + k) & (kIdx - 1))));
        acc = _mm256_add_pd(acc, _mm256_i32gather_pd(t, v, 8));
      }
  });
  GRANVDW_KEEP_X(acc);
  return s / kReps;
}

// Four scalar loads and inserts, as GCC emulates a gather on AVX2.
double gather_emulated(const double* t, const std::uint32_t* idx) {
  __m256d acc = _mm256_setzero_pd();
  const double s = seconds([&] {
    for (long r = 0; r < kReps / 8; ++r)
      for (std::size_t k = 0; k < 32; k += 4) {
        const std::uint32_t* i = idx + ((r * 32 + k) & (kIdx - 1));
        const __m128d lo = _mm_loadh_pd(_mm_load_sd(t + i[0]), t + i[1]);
        const __m128d hi = _mm_loadh_pd(_mm_load_sd(t + i[2]), t + i[3]);
        acc = _mm256_add_pd(acc, _mm256_insertf128_pd(_mm256_castpd128_pd256(lo), hi, 1));
      }
  });
  GRANVDW_KEEP_X(acc);
  return s / kReps;
}

#pragma GCC pop_options

}  // namespace

int main() {
  std::vector<double> table(kTable);
  std::iota(table.begin(), table.end(), 1.0);
  std::vector<std::uint32_t> idx(kIdx + 64);
  std::mt19937 rng(1);
  for (auto& i : idx) i = rng() % kTable;
  const double cycle = cycle_seconds();
  std::printf("cycle %.3f ns (%.2f GHz, from dependent integer adds)\n", cycle * 1e9, 1e-9 / cycle);
  std::printf("%-34s %10s %10s\n", "operation", "cycles", "per lane");
  const auto row = [&](const char* what, double s, int lanes) {
    std::printf("%-34s %10.2f %10.2f\n", what, s / cycle, s / cycle / lanes);
  };
  row("sqrt ymm (4 lanes), throughput", sqrt_ymm(false), 4);
  row("sqrt ymm, latency", sqrt_ymm(true), 4);
  const bool zmm = __builtin_cpu_supports("avx512f");
  if (zmm) row("sqrt zmm (8 lanes), throughput", sqrt_zmm(false), 8);
  if (zmm) row("sqrt zmm, latency", sqrt_zmm(true), 8);
  row("div ymm, throughput", div_ymm(false), 4);
  row("div ymm, latency", div_ymm(true), 4);
  if (zmm) row("div zmm, throughput", div_zmm(false), 8);
  if (zmm) row("div zmm, latency", div_zmm(true), 8);
  row("gather ymm (4 x i32 -> f64), hw", gather_ymm(table.data(), idx.data()), 4);
  row("gather ymm, emulated (4 loads)", gather_emulated(table.data(), idx.data()), 4);
  if (zmm) row("gather zmm (8 x i32 -> f64), hw", gather_zmm(table.data(), idx.data()), 8);
  return 0;
}
