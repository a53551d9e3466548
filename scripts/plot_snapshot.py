#!/usr/bin/python3
"""A lateral snapshot (x against z), particles coloured by phi_loc or q6
(thesis fig. 4.2).

    granvdw-analyze particles RUN.h5 --frames -1 -o particles.csv
    scripts/plot_snapshot.py particles.csv [--run RUN.h5] [--color phi_loc|q6] [--slice W] -o snapshot

Disks have the particle diameter (from --run; 70 um without it); nearer
particles (smaller y) are drawn over farther ones. --slice W shows only the
particles within W/2 diameters of the box's middle in y (default 4 d; 0: the
whole depth), so that the gas in front does not hide the plug. Colours:
phi_loc (default; the scale marks random close packing 0.64 and the crystal
0.74) or q6 (marks hcp 0.485 and fcc 0.575). Particles with fewer than
--min-z neighbours (default 3: gas particles, whose q6 over one or two bonds
is large and means nothing) are drawn light grey. With --run the walls of the
frame are drawn and its time is in the title. With --frame the CSV may hold
several frames. Writes PREFIX.png and PREFIX.pdf.
"""
import plot_common  # noqa: F401  (first: it names the Python that lacks h5py or matplotlib)
import argparse

import numpy as np
from matplotlib.collections import EllipseCollection

from plot_common import open_trajectory, plt, run_parameters, save

GREY_BAD = plt.get_cmap("viridis").with_extremes(bad="lightgrey")


def frame_walls(run, frame):
    """The wall planes (z_lo, z_hi, in m) and the time of file frame `frame` of a trajectory."""
    with open_trajectory(run) as f:
        pos = f["particles/all/position"]
        step, time = int(pos["step"][frame]), float(pos["time"][frame])
        if "observables/wall_position" not in f:
            return None, time
        w = f["observables/wall_position"]
        rows = np.flatnonzero(w["step"][()] == step)
        return (np.asarray(w["value"][rows[0]], dtype=float) if rows.size else None), time


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("particles", help="CSV of granvdw-analyze particles")
    p.add_argument("--run", help="the trajectory, for the diameter")
    p.add_argument("--frame", type=int, help="frame to show (default: the last in the CSV)")
    p.add_argument("--color", choices=("phi_loc", "q6"), default="phi_loc", help="colour by (default phi_loc)")
    p.add_argument("--slice", type=float, default=4.0,
                   help="show the particles within SLICE/2 diameters of the middle in y (0: all; default 4)")
    p.add_argument("--min-z", type=int, default=3,
                   help="grey out particles with fewer neighbours (coordination Z) than this (default 3)")
    p.add_argument("-o", "--output", default="snapshot", help="prefix of the PNG and PDF")
    a = p.parse_args()

    data = np.genfromtxt(a.particles, delimiter=",", names=True)
    frame = a.frame if a.frame is not None else int(data["frame"].max())
    data = data[data["frame"] == frame]
    if data.size == 0:
        raise SystemExit("%s: no particles of frame %d" % (a.particles, frame))
    d = run_parameters(a.run)["d"] if a.run else 70e-6
    walls, when = frame_walls(a.run, frame) if a.run else (None, None)
    if a.slice > 0:
        middle = 0.5 * (data["y"].min() + data["y"].max())
        data = data[np.abs(data["y"] - middle) <= 0.5 * a.slice * d]
    order = np.argsort(-data["y"])  # far first
    x, z = data["x"][order] / d, data["z"][order] / d
    value = np.ma.masked_where(data["Z"][order] < a.min_z, data[a.color][order])  # the map's "bad" colour

    lo, hi = (walls / d) if walls is not None else (z.min() - 0.5, z.max() + 0.5)
    span = x.max() - x.min() + 1
    fig, ax = plt.subplots(figsize=(min(16, 2 + span / (hi - lo) * 3), 3.6), constrained_layout=True)
    disks = EllipseCollection(np.ones_like(x), np.ones_like(x), np.zeros_like(x), units="xy", offsets=np.c_[x, z],
                              offset_transform=ax.transData, array=value, cmap=GREY_BAD, edgecolors="none")
    disks.set_clim(*((0.3, 0.75) if a.color == "phi_loc" else (0, 0.7)))
    ax.add_collection(disks)
    ax.set_xlim(x.min() - 0.5, x.max() + 0.5)
    ax.set_ylim(lo - 0.3, hi + 0.3)
    if walls is not None:
        for w in (lo, hi):
            ax.axhline(w, color="black", lw=2)
    ax.set_aspect("equal")
    ax.set_xlabel("x / d")
    ax.set_ylabel("z / d")
    label = "$\\phi_{loc}$" if a.color == "phi_loc" else "$q_6$"
    bar = fig.colorbar(disks, ax=ax, label=label, fraction=0.03)
    for ref in ((0.64, 0.7405) if a.color == "phi_loc" else (0.485, 0.575)):
        bar.ax.axhline(ref, color="white", lw=0.8)
    depth = "a slice %g d deep" % a.slice if a.slice > 0 else "the whole depth"
    when = "t = %.3g s, " % when if when is not None else "frame %d, " % frame
    ax.set_title("%s%d particles in %s (grey: fewer than %d neighbours)" % (when, data.size, depth, a.min_z),
                 fontsize=10)
    for path in save(fig, a.output):
        print(path)


if __name__ == "__main__":
    main()
