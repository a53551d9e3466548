#!/usr/bin/env bash
# Parks validation runs so that a later session (maybe on a fresh machine) can go on:
#   data/validation/park.sh NAME...
# For each NAME: a granvdw-sim still writing out/validation/NAME.h5 is stopped with
# SIGTERM (it writes its checkpoint and exits 143), the checkpoint is copied to
# data/validation/NAME.h5.ckpt, and the frames after the last step of
# data/validation/series/NAME.csv are added to it (the series is made if missing).
# Stop the queue that started the runs first, or it starts the next one.
# run-point.sh with the run's arguments resumes from the copied checkpoint.
# PYTHON: a Python 3 with h5py and scipy (default Debian's /usr/bin/python3).
set -euo pipefail
cd "$(dirname "$0")/../.."
py=${PYTHON:-/usr/bin/python3}
(($#)) || { echo "usage: $0 NAME..." >&2; exit 2; }
for name in "$@"; do
  out=out/validation/$name.h5
  [[ -f $out ]] || { echo "park: $out does not exist" >&2; exit 1; }
  # granvdw-sim, or the copy of it a queue runs (granvdw-sim.PID)
  mapfile -t pids < <(pgrep -f -- "granvdw-sim[^ ]* .*-o $out( |$)" || true)
  if ((${#pids[@]})); then
    kill -TERM "${pids[@]}"
    while kill -0 "${pids[@]}" 2>/dev/null; do sleep 1; done
  fi
  [[ -f $out.ckpt ]] || { echo "park: $out.ckpt does not exist (the run wrote no checkpoint)" >&2; exit 1; }
  cp "$out.ckpt" "data/validation/$name.h5.ckpt"
  csv=data/validation/series/$name.csv
  if [[ -f $csv ]]; then
    "$py" data/validation/frame_series.py "$out" --every 2 --append "$csv" >/dev/null
  else
    "$py" data/validation/frame_series.py "$out" --every 2 --csv "$csv" >/dev/null
  fi
  echo "park: $name at step $(tail -n 1 "$csv" | cut -d, -f1), checkpoint data/validation/$name.h5.ckpt"
done
