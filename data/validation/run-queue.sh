#!/usr/bin/env bash
# Runs a queue of validation points, WORKERS at a time (one thread each):
#   data/validation/run-queue.sh QUEUE [WORKERS]
# QUEUE has one point a line, "NAME STEPS key=value..." (run-point.sh's
# arguments; '#' starts a comment). Each worker takes the next line not yet
# taken (out/validation/QUEUE.taken records them, under a lock), so a queue
# can be extended while it runs, and stopped by creating
# out/validation/QUEUE.stop (the points running go on; park.sh stops them
# with a checkpoint). The simulator is copied once, so
# a rebuild does not change a campaign half-way.
set -euo pipefail
cd "$(dirname "$0")/../.."
queue=$1; workers=${2:-2}
mkdir -p out/validation
state=out/validation/$(basename "$queue")
bin=out/validation/granvdw-sim.$$
cp "${GRANVDW_SIM:-build/sim/granvdw-sim}" "$bin"
export GRANVDW_SIM=$bin
touch "$state.taken"
next() {
  exec 9>>"$state.taken"
  flock 9
  local line
  while read -r line; do
    line=${line%%#*}
    [[ -z ${line// } ]] && continue
    grep -qxF -- "$line" "$state.taken" && continue
    echo "$line" >&9
    echo "$line"
    break
  done < "$queue"
  exec 9>&-
}
worker() {
  local line
  while [[ ! -e $state.stop ]]; do
    line=$(next)
    [[ -z $line ]] && break
    # shellcheck disable=SC2086
    data/validation/run-point.sh $line || true
  done
}
for ((w = 0; w < workers; w++)); do worker & done
wait
