#!/usr/bin/env python3
"""Quick per-frame structure series of validation runs, readable while they run.

For each trajectory and every k-th frame: its step and time, the gas fraction (particles in
aggregates of fewer than 10 particles, neighbours within 1.01 d, as the
classifier's gas_fraction), the largest aggregate, the mean coordination of
the rest, and the x extent of the largest aggregate. A cheap monitor for
long runs; labels come from `granvdw-analyze classify`.

    data/validation/frame_series.py out/validation/RUN.h5 [--every 10] [--csv OUT.csv]
    data/validation/frame_series.py out/validation/RUN.h5 --every 2 --append data/validation/series/RUN.csv

--append adds the frames after the CSV's last step to it: a run resumed from a committed
checkpoint writes a new trajectory that starts there.
"""
import argparse
import os
import sys

# Runs of older versions hold an HDF5 lock while they write (newer ones write SWMR);
# the default must be set before h5py loads HDF5, hence the imports below it.
os.environ.setdefault("HDF5_USE_FILE_LOCKING", "FALSE")

import h5py  # noqa: E402
import numpy as np  # noqa: E402
from scipy.sparse import coo_matrix  # noqa: E402
from scipy.sparse.csgraph import connected_components  # noqa: E402
from scipy.spatial import cKDTree  # noqa: E402


def frame_row(pos, edges, d, rc=1.01, aggregate_min=10):
    lx, ly, lz = edges
    p = pos.copy()
    p[:, 0] %= lx
    p[:, 1] %= ly
    p[:, 2] -= p[:, 2].min()
    # z is not periodic: a box twice the slab keeps images from meeting.
    tree = cKDTree(p, boxsize=[lx, ly, 2 * lz + 10 * d])
    pairs = tree.query_pairs(rc * d, output_type="ndarray")
    n = len(p)
    g = coo_matrix((np.ones(len(pairs)), (pairs[:, 0], pairs[:, 1])), shape=(n, n))
    _, lab = connected_components(g, directed=False)
    sizes = np.bincount(lab)
    gas = sizes[lab] < aggregate_min
    z = np.bincount(pairs.ravel(), minlength=n)
    big = lab == np.argmax(sizes)
    # x extent of the largest aggregate: the complement of the largest empty gap.
    xs = np.sort(p[big, 0])
    gaps = np.diff(np.concatenate([xs, [xs[0] + lx]]))
    extent = (lx - gaps.max()) / d
    return gas.mean(), sizes.max() / n, z[~gas].mean() if (~gas).any() else 0.0, extent


HEADER = "step,gas_fraction,largest_aggregate,z_dense,x_extent_d,time_s"
FORMAT = ["%d", "%.4f", "%.4f", "%.3f", "%.2f", "%.6g"]


def last_step(csv_path):
    with open(csv_path) as f:
        lines = [line for line in f.read().splitlines() if line]
    if not lines or lines[0] != HEADER:
        sys.exit(f"frame_series.py: {csv_path}: first line is not {HEADER!r}")
    return int(lines[-1].split(",")[0]) if len(lines) > 1 else -1


def picked_frames(steps, every, after=-1):
    """Every k-th frame with step > after, and the last one."""
    frames = [k for k in range(len(steps)) if steps[k] > after]
    return frames[::every] + (frames[-1:] if frames and (len(frames) - 1) % every else [])


def series(path, every, after):
    """Rows of every k-th frame with step > after (and the last frame)."""
    with h5py.File(path, "r", swmr=True) as f:  # runs that are still writing
        d = f["parameters/particles"].attrs["diameter"]
        pos = f["particles/all/position"]
        steps = pos["step"][()]
        times = pos["time"][()]
        edges = f["particles/all/box/edges"][()]
        rows = []
        for k in picked_frames(steps, every, after):
            v = pos["value"][k]
            if not np.all(np.isfinite(v)):
                break
            rows.append((steps[k],) + frame_row(v.astype(float), edges, d) + (times[k],))
    return rows


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("runs", nargs="+")
    ap.add_argument("--every", type=int, default=10, help="every k-th frame")
    out = ap.add_mutually_exclusive_group()
    out.add_argument("--csv", help="write the series of the (single) run here")
    out.add_argument("--append", help="add the (single) run's frames after this CSV's last step to it")
    a = ap.parse_args()
    if (a.csv or a.append) and len(a.runs) != 1:
        ap.error("--csv and --append take one run")
    after = last_step(a.append) if a.append else -1
    for path in a.runs:
        rows = series(path, a.every, after)
        print(f"# {path}")
        print(f"{'step':>10} {'gas':>6} {'largest':>8} {'Z_dense':>8} {'x_extent/d':>10}")
        for r in rows:
            print(f"{r[0]:>10d} {r[1]:6.3f} {r[2]:8.3f} {r[3]:8.2f} {r[4]:10.1f}")
        if a.csv:
            np.savetxt(a.csv, np.array(rows), delimiter=",", header=HEADER, comments="", fmt=FORMAT)
        elif a.append and rows:
            with open(a.append, "a") as f:
                np.savetxt(f, np.array(rows), delimiter=",", fmt=FORMAT)


if __name__ == "__main__":
    main()
