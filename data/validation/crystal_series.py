#!/usr/bin/env python3
"""Crystallisation of a validation run, frame by frame.

For every k-th frame: the dense part (phi_loc >= 0.3), the solid-like particles (xi >= 6
connections, thesis 2.6), the largest solid cluster and the particles with xi = 12 (thesis
fig. 5.3), all as fractions of N; the solid share of the dense part; and the mode of
phi_loc over the dense part (bins of 0.01: ~0.64 for a random close packed plug, ~0.74
for a crystal). The per-particle values
are granvdw-analyze's (`particles`); this script only counts them.

    data/validation/crystal_series.py out/validation/RUN.h5 [--every 20] [--csv OUT.csv]
"""
import argparse
import os
import subprocess
import sys
import tempfile

os.environ.setdefault("HDF5_USE_FILE_LOCKING", "FALSE")

import h5py  # noqa: E402
import numpy as np  # noqa: E402
from frame_series import picked_frames  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
HEADER = "step,time_s,dense_fraction,solid_fraction,solid_of_dense,largest_solid_cluster,xi12_fraction,phi_loc_mode"


def frame_row(d):
    n = len(d)
    clusters = d["cluster"][d["cluster"] >= 0].astype(int)
    largest = np.bincount(clusters).max() if len(clusters) else 0
    dense = d["phi_loc"] >= 0.3
    solid = d["solid"] > 0
    counts, edges = np.histogram(d["phi_loc"][dense], bins=50, range=(0.3, 0.8))
    mode = 0.5 * (edges[counts.argmax()] + edges[counts.argmax() + 1]) if dense.any() else float("nan")
    # A crystal's surface particles are solid-like but face the gas with large
    # Voronoi cells (phi_loc < 0.3): the share of the dense part counts only
    # the dense ones.
    of_dense = (solid & dense).sum() / dense.sum() if dense.any() else 0.0
    return (dense.mean(), solid.mean(), of_dense, largest / n, (d["xi"] >= 12).mean(), mode)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("run")
    ap.add_argument("--every", type=int, default=20, help="every k-th frame (and the last)")
    ap.add_argument("--csv", help="write the series here")
    ap.add_argument("--analyze", default=os.path.join(ROOT, "build", "analysis", "cli", "granvdw-analyze"))
    a = ap.parse_args()
    with h5py.File(a.run, "r", swmr=True) as f:  # runs that are still writing
        steps = f["particles/all/position/step"][()]
        times = f["particles/all/position/time"][()]
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        out = os.path.join(tmp, "particles.csv")
        for k in picked_frames(steps, a.every):
            cmd = [a.analyze, "particles", a.run, "--frames", str(k), "--threads", "1", "-q", "-o", out]
            done = subprocess.run(cmd, capture_output=True, text=True)
            if done.returncode:
                sys.exit(f"crystal_series.py: {' '.join(cmd)} failed: {done.stderr.strip()}")
            rows.append((steps[k], times[k]) + frame_row(np.genfromtxt(out, delimiter=",", names=True)))
    print(f"# {a.run}")
    print(f"{'step':>10} {'time/s':>7} {'dense':>6} {'solid':>6} {'of dense':>8} {'largest':>8} {'xi=12':>6} "
          f"{'phi_mode':>8}")
    for r in rows:
        print(f"{r[0]:>10d} {r[1]:7.2f} " + " ".join(f"{x:{w}.3f}" for x, w in zip(r[2:], (6, 6, 8, 8, 6, 8))))
    if a.csv:
        np.savetxt(a.csv, np.array(rows), delimiter=",", header=HEADER, comments="",
                   fmt=["%d", "%.6g"] + ["%.4f"] * 5 + ["%.3f"])


if __name__ == "__main__":
    main()
