#!/usr/bin/env bash
# The sweep workflow for real (tests/sweep/CMakeLists.txt):
#   run_sweep_test.sh BUILD_DIR WORK_DIR
# 1. data/sweeps/tiny.toml (2 x 2 points, random + anneal) through Snakemake:
#    the table has its 6 rows with labels, the picture exists, the anneal
#    runs started from the random run at the higher A;
# 2. a second invocation has nothing to do (finished points are kept);
# 3. a sweep with a point the simulator rejects still classifies the other
#    point and writes the table with a failed row; scripts/sweep retries it,
#    exits non-zero and keeps the sweep and bin of a user's --config;
# 4. the same through the SLURM profile, with sbatch/sacct stand-ins that run
#    the job scripts locally.
# Exits 77 (skipped) without snakemake or Debian's matplotlib.
set -euo pipefail
build=$(realpath "$1")
work=$(realpath -m "$2")
repo=$(cd "$(dirname "$0")/../.." && pwd)
command -v snakemake >/dev/null || { echo "snakemake missing: skipped"; exit 77; }
/usr/bin/python3 -c "import matplotlib, h5py, numpy" 2>/dev/null || { echo "matplotlib/h5py missing: skipped"; exit 77; }

fail() { echo "FAIL: $*" >&2; exit 1; }
rows() { tail -n +2 "$1" | grep -c . || true; }
sweep() {  # sweep FILE DIR [snakemake args]
  local file=$1 dir=$2
  shift 2
  snakemake -s "$repo/workflow/Snakefile" --directory "$dir" --config sweep="$file" bin="$build" \
    --cores 2 --keep-going -q "$@" >"$dir.log" 2>&1 || { cat "$dir.log"; fail "snakemake on $file"; }
}

rm -rf "$work"
mkdir -p "$work"

echo "1. tiny sweep"
sweep "$repo/data/sweeps/tiny.toml" "$work/tiny"
table="$work/tiny/phase_diagram.csv"
[[ $(rows "$table") == 6 ]] || fail "expected 6 rows in $table"
for f in phase_diagram.md phase_diagram.png phase_diagram.pdf boundary.csv; do
  [[ -s "$work/tiny/$f" ]] || fail "missing $f"
done
/usr/bin/python3 - "$table" <<'EOF'
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
labels = {"cluster", "RCP-G", "PC-G", "L-G", "homogeneous-gas", "homogeneous-liquid", "traveling-wave"}
assert all(r["label"] in labels for r in rows), [r["label"] for r in rows]
assert sorted(r["protocol"] for r in rows) == ["anneal"] * 2 + ["random"] * 4
# Both protocols at A = 0.3: the metastability verdict is filled in.
assert all(r["metastable"] in ("yes", "no") for r in rows if r["A_d"] == "0.3"), rows
assert all(float(r["margin"]) >= 0 and 1 <= int(r["frames"]) <= 5 for r in rows)
EOF
grep -q "init.from=runs/A0.5_fil0.16_s1_random.h5" "$work/tiny/logs/A0.3_fil0.16_s1_anneal.sim.log" ||
  fail "the anneal run did not start from the random run at A = 0.5"

echo "2. nothing to redo"
snakemake -s "$repo/workflow/Snakefile" --directory "$work/tiny" --config sweep="$repo/data/sweeps/tiny.toml" \
  bin="$build" --cores 1 --dry-run 2>&1 | grep -q "Nothing to be done" || fail "a finished sweep would rerun"

echo "3. a failing point"
sweep "$repo/tests/sweep/failing.toml" "$work/failing"
table="$work/failing/phase_diagram.csv"
[[ $(rows "$table") == 2 ]] || fail "expected 2 rows in $table"
grep -q ",failed," "$table" || fail "no failed row"
grep -q "random sequential placement" "$table" || fail "the failed row does not say why"
[[ $(grep -c ",homogeneous-gas,\|,cluster,\|,RCP-G,\|,PC-G,\|,homogeneous-liquid," "$table") == 1 ]] ||
  fail "the good point was not classified"

echo "3b. scripts/sweep: a failed point retried, the exit status non-zero, a user's --config merged"
status=0
"$repo/scripts/sweep" "$repo/tests/sweep/failing.toml" -o "$work/failing" --bin "$build" -j 2 \
  -- --config retry_failed=true >"$work/failing-sweep.log" 2>&1 || status=$?
((status != 0)) || { cat "$work/failing-sweep.log"; fail "scripts/sweep exited 0 with a failed point"; }
grep -q "failed points: 1" "$work/failing-sweep.log" || fail "scripts/sweep did not name its failed points"
grep -q "random sequential placement" "$work/failing/logs/"*.sim.log || fail "the failed point was not retried"

echo "4. through the SLURM profile"
fake="$work/fake-slurm"
mkdir -p "$fake/state"
cat >"$fake/sbatch" <<'EOF'
#!/usr/bin/env bash
# Runs the job script in the background and prints a job id, as sbatch --parsable.
out=/dev/null
for a in "$@"; do [[ $a == --output=* ]] && out=${a#--output=}; done
id=$$$RANDOM
( bash "${@: -1}" >"${out//%j/$id}" 2>&1; echo $? >"$FAKE_SLURM/$id" ) &
echo "$id"
EOF
cat >"$fake/sacct" <<'EOF'
#!/usr/bin/env bash
# sacct -j ID ...: COMPLETED or FAILED once the job has ended, else RUNNING.
f="$FAKE_SLURM/$2"
if [[ -f $f ]]; then [[ $(cat "$f") == 0 ]] && echo COMPLETED || echo FAILED; else echo RUNNING; fi
EOF
chmod +x "$fake/sbatch" "$fake/sacct"
# CI=true makes Snakemake poll job status every second instead of every ten.
FAKE_SLURM="$fake/state" PATH="$fake:$PATH" CI=true \
  sweep "$repo/tests/sweep/failing.toml" "$work/slurm" --profile "$repo/workflow/profiles/slurm" -j 4
[[ $(rows "$work/slurm/phase_diagram.csv") == 2 ]] || fail "the SLURM sweep has no table"
ls "$work/slurm/logs/slurm/"simulate-* >/dev/null 2>&1 || fail "no simulate job went through sbatch"

echo "sweep workflow: all passed"
