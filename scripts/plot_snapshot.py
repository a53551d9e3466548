#!/usr/bin/python3
"""A lateral snapshot (x against z), particles coloured by q6 (thesis fig. 4.2).

    granvdw-analyze particles RUN.h5 --frames -1 -o particles.csv
    scripts/plot_snapshot.py particles.csv [--run RUN.h5] -o snapshot

Disks have the particle diameter (from --run; 70 um without it); nearer
particles (smaller y) are drawn over farther ones. The colour scale marks
hcp (0.485) and fcc (0.575). Particles with fewer than --min-z neighbours
(default 3: gas particles, whose q6 over one or two bonds is large and means
nothing) are drawn light grey instead. With --frame the CSV may hold several
frames.
Writes PREFIX.png and PREFIX.pdf.
"""
import argparse

import numpy as np
from matplotlib.collections import EllipseCollection

from plot_common import plt, run_parameters, save

GREY_BAD = plt.get_cmap("viridis").with_extremes(bad="lightgrey")


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("particles", help="CSV of granvdw-analyze particles")
    p.add_argument("--run", help="the trajectory, for the diameter")
    p.add_argument("--frame", type=int, help="frame to show (default: the last in the CSV)")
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
    order = np.argsort(-data["y"])  # far first
    x, z, q6 = data["x"][order] / d, data["z"][order] / d, data["q6"][order]
    few = data["Z"][order] < a.min_z
    q6 = np.ma.masked_where(few, q6)  # drawn in the colour map's "bad" colour

    span = x.max() - x.min() + 1
    height = z.max() - z.min() + 1
    fig, ax = plt.subplots(figsize=(min(16, 2 + span / height * 3), 3.6), constrained_layout=True)
    disks = EllipseCollection(np.ones_like(x), np.ones_like(x), np.zeros_like(x), units="xy", offsets=np.c_[x, z],
                              offset_transform=ax.transData, array=q6, cmap=GREY_BAD, edgecolors="none")
    disks.set_clim(0, 0.7)
    ax.add_collection(disks)
    ax.set_xlim(x.min() - 0.5, x.max() + 0.5)
    ax.set_ylim(z.min() - 0.5, z.max() + 0.5)
    ax.set_aspect("equal")
    ax.set_xlabel("x / d")
    ax.set_ylabel("z / d")
    bar = fig.colorbar(disks, ax=ax, label="$q_6$", fraction=0.03)
    for ref in (0.485, 0.575):
        bar.ax.axhline(ref, color="white", lw=0.8)
    ax.set_title("frame %d, %d particles (grey: fewer than %d neighbours)" % (frame, data.size, a.min_z))
    for path in save(fig, a.output):
        print(path)


if __name__ == "__main__":
    main()
