#!/usr/bin/python3
"""Phase diagram in (A/d, phi), one marker per label (thesis fig. 4.1).

    scripts/plot_phase_diagram.py phase_diagram.csv -o phase_diagram [--eps 0.9]
        [--energy-scale energy_scale.csv]

Input: a table of `granvdw-analyze table`. Runs of one point (seeds,
protocols) share a marker: their common label, or -- when they disagree --
the random start's label ringed in red (metastable, thesis 3.4.2). Rows of
other eps, H, g, h0 or damping convention than the chosen ones are left out
(default: the most common), so runs of two models never share a marker.
--energy-scale adds the contours ln(T_g/U_vdw) = -1, 0, 1 of `granvdw-analyze
predict` (thesis fig. 3.5), and says so when none falls on the map. Writes
PREFIX.png and PREFIX.pdf.
"""
import plot_common  # noqa: F401  (first: it names the Python that lacks h5py or matplotlib)
import argparse
import collections
import csv
import sys

import numpy as np

from plot_common import STYLES, plt, save


def most_common(rows, key):
    values = [r[key] for r in rows if r[key] != ""]
    return collections.Counter(values).most_common(1)[0][0] if values else ""


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("table")
    p.add_argument("-o", "--output", default="phase_diagram", help="prefix of the PNG and PDF")
    p.add_argument("--eps", help="restitution coefficient to show")
    p.add_argument("--hamaker", help="Hamaker constant to show")
    p.add_argument("--gravity", help="gravity to show")
    p.add_argument("--h0", help="vdW cut-off h0 (m) to show")
    p.add_argument("--damping-mass", help="dashpot convention to show (reduced, particle)")
    p.add_argument("--energy-scale", help="CSV of granvdw-analyze predict")
    a = p.parse_args()

    with open(a.table, newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        raise SystemExit("%s: no rows" % a.table)
    chosen = {"eps": a.eps, "hamaker": a.hamaker, "g": a.gravity}
    # Tables written before 0.2.0 have no model columns.
    for key, value in (("h0", a.h0), ("damping_mass", a.damping_mass)):
        if key in rows[0]:
            chosen[key] = value
    for key in chosen:
        if chosen[key] is None:
            chosen[key] = most_common(rows, key)
    shown = [r for r in rows if all(r[k] == v or r[k] == "" for k, v in chosen.items())]

    points = collections.defaultdict(list)
    for r in shown:
        points[(float(r["A_d"]), round(float(r["phi"]), 4))].append(r)

    fig, ax = plt.subplots(figsize=(6.4, 4.8))
    if a.energy_scale:
        m = np.genfromtxt(a.energy_scale, delimiter=",", names=True)
        amps, fills = np.unique(m["A_d"]), np.unique(m["phi"])
        z = m["ln_ratio"].reshape(len(fills), len(amps))
        levels = [v for v in (-1, 0, 1) if np.nanmin(z) <= v <= np.nanmax(z)]
        if not levels:
            # Said, not drawn silently: the window of thesis 3.3 lies outside the map.
            print(f"{a.energy_scale}: ln(T_g/U_vdw) spans {np.nanmin(z):.2f} to {np.nanmax(z):.2f} here, so none of "
                  "the contours -1, 0, 1 falls on the map (widen the range of granvdw-analyze predict)",
                  file=sys.stderr)
            ax.text(0.01, 0.99, "ln(T_g/U) from %.2f to %.2f: no contour in range" % (np.nanmin(z), np.nanmax(z)),
                    transform=ax.transAxes, va="top", fontsize=7, color="grey")
        else:
            cs = ax.contour(amps, fills, z, levels=levels, colors="grey",
                            linestyles=[{-1: "--", 0: ":", 1: "--"}[v] for v in levels],
                            linewidths=0.8)
            ax.clabel(cs, fmt={-1: "ln(T_g/U) = -1", 0: "0", 1: "1"}, fontsize=7)

    drawn = set()
    ringed = False
    for (amp, phi), group in sorted(points.items()):
        labels = [r["label"] for r in group if r["label"] != "failed"]
        random = [r["label"] for r in group if r["protocol"] == "random" and r["label"] != "failed"]
        label = (random or labels or ["failed"])[0]
        style = dict(STYLES.get(label, dict(marker="?", color="red", label=label)))
        legend = style.pop("label")
        style.setdefault("edgecolors", "black" if label != "failed" else None)
        ax.scatter([amp], [phi], s=70, zorder=3, label=legend if label not in drawn else None, **style)
        drawn.add(label)
        if len(set(labels)) > 1:
            ax.scatter([amp], [phi], s=260, facecolors="none", edgecolors="red", linewidths=1.5, zorder=2,
                       label=None if ringed else "metastable (protocols disagree)")
            ringed = True

    ax.set_xlabel("A / d")
    ax.set_ylabel(r"$\bar\phi$")
    title = "eps = %s" % chosen["eps"]
    if chosen["hamaker"]:
        title += ", Hamaker %s J" % chosen["hamaker"]
    if chosen["g"] not in ("", "0"):
        title += ", g = %s m/s$^2$" % chosen["g"]
    if chosen.get("h0"):
        title += ", h0 = %s m" % chosen["h0"]
    if chosen.get("damping_mass"):
        title += ", %s mass" % chosen["damping_mass"]
    ax.set_title(title)
    amps = [k[0] for k in points]
    fills = [k[1] for k in points]
    pad_a = 0.1 * (max(amps) - min(amps) or 0.2)
    pad_f = 0.1 * (max(fills) - min(fills) or 0.05)
    ax.set_xlim(min(amps) - pad_a, max(amps) + pad_a)
    ax.set_ylim(min(fills) - pad_f, max(fills) + pad_f)
    ax.legend(fontsize=8, loc="best", framealpha=0.9)
    ax.grid(alpha=0.3)
    for path in save(fig, a.output):
        print(path)


if __name__ == "__main__":
    main()
