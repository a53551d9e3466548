#!/usr/bin/python3
"""A run's phase label over time, with the evidence the decisions read.

    granvdw-analyze classify RUN.h5 --series 2 -o labels.csv
    scripts/plot_label_series.py labels.csv [more.csv ...] -o label_series

Top: the label of each window as a coloured band (one row per CSV, in the
colours of the phase diagram), its margin as the band's height; below: the
gas (free particles, the share of N with no neighbour outside the dense
part), the largest aggregate, the crystalline share of the dense part and
the dense mode's phi_pmax against time (random close packing 0.64 and the
crystal 0.74 marked). Writes PREFIX.png and PREFIX.pdf.
"""
import plot_common  # noqa: F401  (first: it names the Python that lacks h5py or matplotlib)
import argparse
import csv
import os

from plot_common import STYLES, plt, save

EVIDENCE = [("free_fraction", "free particles (gas)"), ("largest_aggregate", "largest aggregate"),
            ("crystalline_fraction", "crystalline share of the dense part")]


def read(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        raise SystemExit(f"{path}: no windows (is it the CSV of classify --series?)")
    missing = {"t_start_s", "t_end_s", "label", "margin", "phi_pmax"} - set(rows[0])
    if missing:
        raise SystemExit(f"{path}: not a label series, missing column(s) {', '.join(sorted(missing))}")
    return rows


def number(v):
    try:
        return float(v)
    except ValueError:
        return float("nan")


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("series", nargs="+", help="CSV of granvdw-analyze classify --series")
    p.add_argument("-o", "--output", default="label_series", help="prefix of the PNG and PDF")
    a = p.parse_args()
    runs = [(os.path.splitext(os.path.basename(s))[0], read(s)) for s in a.series]

    fig, axes = plt.subplots(3, 1, figsize=(8, 7.5), sharex=True,
                             gridspec_kw=dict(height_ratios=[0.35 + 0.35 * len(runs), 2, 1.5]))
    band, frac, phi = axes
    seen = set()
    for k, (name, rows) in enumerate(runs):
        for r in rows:
            t0, t1, label = number(r["t_start_s"]), number(r["t_end_s"]), r["label"]
            style = STYLES.get(label, STYLES["failed"])
            h = 0.3 + 0.6 * min(number(r["margin"]), 1.0)
            band.fill_between([t0, t1], k - h / 2, k + h / 2, color=style["color"],
                              edgecolor=style.get("edgecolors", "none"), linewidth=0.5,
                              label=None if label in seen else style["label"])
            seen.add(label)
    band.set_yticks(range(len(runs)), [n for n, _ in runs])
    band.set_ylim(-0.6, len(runs) - 0.4)
    band.set_title("phase label per window (band height: margin)")
    band.legend(loc="upper left", bbox_to_anchor=(1.01, 1), fontsize=8, frameon=False)
    for name, rows in runs:
        t = [0.5 * (number(r["t_start_s"]) + number(r["t_end_s"])) for r in rows]
        for (key, text), ls in zip(EVIDENCE, ("-", "--", ":")):
            frac.plot(t, [number(r[key]) for r in rows], ls, marker=".",
                      label=f"{text}" + (f" ({name})" if len(runs) > 1 else ""))
        phi.plot(t, [number(r["phi_pmax"]) for r in rows], marker=".", label=name)
    frac.set_ylim(-0.02, 1.02)
    frac.set_ylabel("share")
    frac.legend(loc="upper left", bbox_to_anchor=(1.01, 1), fontsize=8, frameon=False)
    for value, text in ((0.64, "RCP"), (0.7405, "crystal")):
        phi.axhline(value, color="grey", lw=0.8, ls="--")
        phi.text(phi.get_xlim()[0], value, " " + text, va="bottom", fontsize=8, color="grey")
    phi.set_ylabel("phi_pmax (dense mode)")
    phi.set_xlabel("time (s)")
    for path in save(fig, a.output):
        print(path)


if __name__ == "__main__":
    main()
