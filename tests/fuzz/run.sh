#!/usr/bin/env bash
# Builds the libFuzzer targets (clang, ASan + UBSan) in build-fuzz/ and runs
# each for a fixed time from its committed seeds; then every file under
# regressions/ once through its target. Exits non-zero on any finding, whose
# input is left in build-fuzz/artifacts/.
#   tests/fuzz/run.sh            60 s per target
#   FUZZ_SECONDS=600 tests/fuzz/run.sh
set -euo pipefail
cd "$(dirname "$0")/../.."
seconds=${FUZZ_SECONDS:-60}
build=build-fuzz

CC=clang CXX=clang++ cmake -S . -B "$build" -DGRANVDW_FUZZ=ON -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
cmake --build "$build" -j"$(nproc)" --target fuzz_config fuzz_h5md_reader fuzz_h5md_raw fuzz_lammps_dump >/dev/null

export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=0}
artifacts="$build/artifacts"
mkdir -p "$artifacts"
status=0
fuzz() {  # target seeds
  local work="$build/corpus-$1"
  mkdir -p "$work"
  echo "fuzz: $1 for ${seconds} s from tests/fuzz/$2"
  if ! "$build/tests/fuzz/$1" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -seed=1 \
      -print_final_stats=1 -artifact_prefix="$artifacts/$1-" "$work" "tests/fuzz/$2" >"$build/$1.log" 2>&1; then
    tail -40 "$build/$1.log"
    echo "fuzz: $1 FAILED (input in $artifacts)"
    status=1
  else
    grep -E "^stat::number_of_executed_units|^#[0-9]+ *DONE" "$build/$1.log" || true
  fi
}
fuzz fuzz_config corpus-config
fuzz fuzz_h5md_reader corpus-h5md-struct
fuzz fuzz_lammps_dump corpus-lammps

# The crashes found so far, each fixed: run once (no fuzzing).
for f in tests/fuzz/regressions/*; do
  case "$f" in
    *.toml) target=fuzz_config ;;
    *.h5md) target=fuzz_h5md_raw ;;
    *.dump) target=fuzz_lammps_dump ;;
    *) target=fuzz_h5md_reader ;;
  esac
  if ! "$build/tests/fuzz/$target" -timeout=30 "$f" >"$build/regression.log" 2>&1; then
    tail -20 "$build/regression.log"
    echo "fuzz: regression $f FAILED"
    status=1
  fi
done
if ((status == 0)); then echo "fuzz: 3 targets, $(ls tests/fuzz/regressions | wc -l) regressions: no finding"; fi
exit $status
