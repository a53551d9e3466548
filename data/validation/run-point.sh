#!/usr/bin/env bash
# One validation state point in the background-friendly form used by docs/validation.md:
#   data/validation/run-point.sh NAME STEPS [key=value]...
# writes out/validation/NAME.h5 (+ .ckpt, .log) from data/thesis.toml with the overrides,
# one thread, niced. If out/validation/NAME.h5.ckpt or data/validation/NAME.h5.ckpt exists
# the run is resumed from it (a run on another machine continues a committed checkpoint).
set -euo pipefail
cd "$(dirname "$0")/../.."
name=$1; steps=$2; shift 2
sets=()
# Output intervals are in steps of 1e-6 s; a run with another run.dt keeps
# them in time (frames 0.05 s apart), so runs of different steps compare frame
# by frame.
per=1
for s in "$@"; do
  sets+=(--set "$s")
  if [[ $s == run.dt=* ]]; then per=$(awk -v dt="${s#run.dt=}" 'BEGIN { printf "%.10g", 1e-6 / dt }'); fi
done
every() { awk -v n="$1" -v f="$per" 'BEGIN { printf "%d", n * f + 0.5 }'; }
out=out/validation/$name.h5
mkdir -p out/validation
sim=${GRANVDW_SIM:-build/sim/granvdw-sim}
common=(data/thesis.toml -o "$out" --threads 1 --quiet "${sets[@]}"
        --set run.steps="$steps" --set output.snapshot_every="$(every 50000)"
        --set output.thermo_every="$(every 10000)" --set output.checkpoint_every="$(every 250000)"
        --set output.double_precision=false)
resume=()
if [[ -f $out.ckpt ]]; then
  resume=(--resume)
elif [[ -f data/validation/$name.h5.ckpt ]]; then
  # A committed checkpoint of an earlier run: continue from its state.
  cp "data/validation/$name.h5.ckpt" "$out.ckpt"
  rm -f "$out"
  resume=(--resume)
fi
echo "$(date -u +%FT%TZ) start $name steps=$steps $* ${resume[*]}" >> "out/validation/$name.log"
rc=0
nice -n 19 "$sim" "${common[@]}" "${resume[@]}" >> "out/validation/$name.log" 2>&1 || rc=$?
# 143: stopped by SIGTERM with a checkpoint (copy it to data/validation/ to go on elsewhere).
echo "$(date -u +%FT%TZ) end $name rc=$rc" >> "out/validation/$name.log"
exit "$rc"
