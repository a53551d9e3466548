#!/usr/bin/python3
"""The gas fraction late in each run against the drive amplitude, beside the thesis's phases.

One point per frame_series.py CSV: the mean gas fraction over the last --late share of
the run's simulated time, at the amplitude in its name (`-A0.40-`). A cluster sits at
0, a plug beside gas in between, a homogeneous gas at 1. The thesis's observations along
the line are drawn as bands over the amplitudes they name.

    data/validation/plot_line.py SERIES.csv... -o FIG.png [--late 0.2] [--title T]
"""
import argparse
import os
import re

import matplotlib
import numpy as np

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from plot_series import read  # noqa: E402  (this folder is the script's path)

# The thesis at phi = 0.16 (docs/model.md, published observations): RCP-G at 0.35-0.40 d,
# PC-G at 0.50 d (the RCP-G/PC-G boundary near 0.42 d, nearly independent of phi), a
# homogeneous gas at 0.60 d; below ~0.35 d a cluster. Between 0.50 d and 0.60 d it reports
# nothing, so that stays blank.
THESIS_BANDS = [(0.28, 0.35, "cluster", "0.85"), (0.35, 0.40, "RCP-G", "0.70"),
                (0.42, 0.52, "PC-G", "0.55"), (0.58, 0.62, "gas", "0.92")]


def late_gas(path, late):
    t, data = read(path)
    keep = t >= t[-1] * (1 - late)
    return float(np.mean(data["gas_fraction"][keep])), float(t[-1])


def amplitude(path):
    found = re.search(r"-A(\d+\.\d+)-", os.path.basename(path))
    if not found:
        raise SystemExit(f"plot_line.py: {path}: no amplitude (-A0.40-) in the name")
    return float(found.group(1))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("series", nargs="+")
    ap.add_argument("-o", "--output", required=True)
    ap.add_argument("--late", type=float, default=0.2, help="share of the run's time averaged, from its end")
    ap.add_argument("--title", default="")
    a = ap.parse_args()
    fig, ax = plt.subplots(figsize=(6.4, 3.8))
    for lo, hi, name, grey in THESIS_BANDS:
        ax.axvspan(lo, hi, color=grey, zorder=0)
        ax.text(0.5 * (lo + hi), 1.08, name, ha="center", va="bottom", fontsize=8)
    for path in a.series:
        gas, end = late_gas(path, a.late)
        name = os.path.splitext(os.path.basename(path))[0]
        second = "seed2" in name
        ax.plot(amplitude(path), gas, "s" if second else "o", color="C1" if second else "C0", zorder=2)
        ax.annotate(f"{end:.0f} s", (amplitude(path), gas), textcoords="offset points",
                    xytext=(4, 4) if second else (4, -10), fontsize=7)
    ax.plot([], [], "o", color="C0", label="seed 1")
    ax.plot([], [], "s", color="C1", label="seed 2")
    ax.set_xlabel("drive amplitude A (d)")
    ax.set_ylabel(f"gas fraction, last {100 * a.late:.0f} % of the run")
    ax.set_ylim(-0.05, 1.2)
    ax.set_title(a.title, fontsize=10)
    ax.legend(fontsize=8, loc="center left")
    fig.tight_layout()
    fig.savefig(a.output, dpi=120)


if __name__ == "__main__":
    main()
