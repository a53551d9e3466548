#!/usr/bin/python3
"""One column of frame_series.py's CSVs against time, one line per run.

Runs at different time steps compare at the same time, not the same step:
the x axis is the CSV's time_s column.

    data/validation/plot_series.py SERIES.csv... -o FIG.png [--column gas_fraction] [--title T] [--logy]
"""
import argparse
import os

import matplotlib
import numpy as np

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read(path):
    data = np.genfromtxt(path, delimiter=",", names=True)
    if "time_s" not in data.dtype.names:
        raise SystemExit(f"plot_series.py: {path} has no column 'time_s'")
    return data["time_s"], data


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("series", nargs="+")
    ap.add_argument("-o", "--output", required=True)
    ap.add_argument("--column", default="gas_fraction")
    ap.add_argument("--title", default="")
    ap.add_argument("--logy", action="store_true", help="logarithmic y axis (a gas fraction's tail)")
    a = ap.parse_args()
    many = len(a.series) > 5  # then the legend goes beside the axes, off the lines
    fig, ax = plt.subplots(figsize=(8.4 if many else 6.4, 3.8))
    for path in a.series:
        t, data = read(path)
        if a.column not in data.dtype.names:
            raise SystemExit(f"plot_series.py: {path} has no column {a.column!r}")
        ax.plot(t, data[a.column], marker=".", label=os.path.splitext(os.path.basename(path))[0])
    ax.set_xlabel("time (s)")
    ax.set_ylabel(a.column.replace("_", " "))
    ax.set_title(a.title)
    if a.logy:
        ax.set_yscale("log")
    if many:
        ax.legend(fontsize=8, loc="upper left", bbox_to_anchor=(1.02, 1.0))
    else:
        ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(a.output, dpi=120)


if __name__ == "__main__":
    main()
