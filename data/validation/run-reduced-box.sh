#!/bin/bash
# Reduced-box validation runs (docs/model.md: peer runs in a 40 d x 10 d box, phi = 0.16).
cd "$(dirname "$0")/../.."
for A in 0.36 0.50 0.60; do
  nice -n 10 build/sim/granvdw-sim data/demo.toml -o out/validation/A$A.h5 --force --quiet --threads 1 \
    --set drive.amplitude=$A --set vdw.h0=1e-10 --set run.steps=3000000 --set output.snapshot_every=50000 \
    --set output.thermo_every=10000 --set output.checkpoint_every=500000
  echo "A=$A done $(date)"
done
