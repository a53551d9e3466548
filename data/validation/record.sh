#!/usr/bin/env bash
# Records what a validation run's labels rest on, small enough to commit, so
# that every label of docs/validation.md can be re-derived without the run:
#   data/validation/record.sh NAME [WINDOW_S]
# from out/validation/NAME.h5:
#   series/NAME.csv   per-frame structure (frame_series.py, every 2nd frame)
#   labels/NAME.csv   the label series, windows of WINDOW_S (default 2 s):
#                     granvdw-analyze classify --series
#   reports/NAME.json classify --json of the last window, the label the
#                     document quotes
# ANALYZE: granvdw-analyze (default build/analysis/cli/granvdw-analyze);
# PYTHON: a Python 3 with h5py and scipy (default Debian's /usr/bin/python3).
set -euo pipefail
cd "$(dirname "$0")/../.."
name=$1; window=${2:-2}
run=out/validation/$name.h5
[[ -f $run ]] || { echo "record: $run does not exist" >&2; exit 1; }
analyze=${ANALYZE:-build/analysis/cli/granvdw-analyze}
py=${PYTHON:-/usr/bin/python3}
mkdir -p data/validation/labels data/validation/reports
"$py" data/validation/frame_series.py "$run" --every 2 --csv "data/validation/series/$name.csv" >/dev/null
"$analyze" classify "$run" --series "$window" --threads 1 -o "data/validation/labels/$name.csv" 2>/dev/null
last=$(tail -n 1 "data/validation/labels/$name.csv" | cut -d, -f3)
"$analyze" classify "$run" --json --from "$last" --spacing-time "$(awk -v w="$window" 'BEGIN { print w / 4 }')" \
  --threads 1 -o "data/validation/reports/$name.json" 2>/dev/null
echo "record: $name: $(tail -n 1 "data/validation/labels/$name.csv" | cut -d, -f1,2,6,7)"
