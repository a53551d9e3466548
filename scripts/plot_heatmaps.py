#!/usr/bin/python3
"""Heat maps of the q6, Z and xi distributions against A/d at one phi
(thesis figs. 4.6-4.8).

    granvdw-analyze observables RUN.h5 --frames=-20: -o obs.h5     (per run)
    scripts/plot_heatmaps.py obs_*.h5 [--phi 0.16] -o heatmaps

Each observables file contributes one column: its distributions over the
frames it was made from, at the A/d of its source run (read from the run's
/parameters). --phi keeps the runs within 0.002 of it (default: all, which
should share one phi). Writes PREFIX.png and PREFIX.pdf.
"""
import plot_common  # noqa: F401  (first: it names the Python that lacks h5py or matplotlib)
import argparse
import os

import h5py
import matplotlib.colors as colors
import numpy as np

from plot_common import plt, run_parameters, save, source_of

QUANTITIES = [("q6", "$q_6$"), ("Z", "Z"), ("xi", r"$\xi$")]


def load(path):
    source = source_of(path)
    if not os.path.exists(source):  # relative to where the analysis ran
        source = os.path.join(os.path.dirname(os.path.abspath(path)), "..", source)
    par = run_parameters(source)
    with h5py.File(path, "r") as f:
        dists = {q: (f["distributions/%s/edges" % q][()], f["distributions/%s/density" % q][()])
                 for q, _ in QUANTITIES}
    return par, dists


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("observables", nargs="+", help="HDF5 files of granvdw-analyze observables")
    p.add_argument("--phi", type=float)
    p.add_argument("-o", "--output", default="heatmaps", help="prefix of the PNG and PDF")
    a = p.parse_args()

    runs = [load(path) for path in a.observables]
    if a.phi is not None:
        runs = [r for r in runs if abs(r[0]["phi"] - a.phi) < 2e-3]
    if not runs:
        raise SystemExit("no run at that phi")
    runs.sort(key=lambda r: r[0]["A_d"])
    amps = np.array([r[0]["A_d"] for r in runs])
    # Every column equally wide, centred on its A/d: the closest spacing (a
    # lone run 0.1); unevenly spaced runs leave white gaps between columns
    # rather than columns that look like more (or less) data.
    width = float(np.min(np.diff(amps))) if len(amps) > 1 else 0.1
    a_edges = np.ravel(np.column_stack([amps - width / 2, amps + width / 2]))

    fig, axes = plt.subplots(1, 3, figsize=(13, 4), constrained_layout=True)
    for ax, (q, title) in zip(axes, QUANTITIES):
        edges = runs[0][1][q][0]
        density = np.array([r[1][q][1] for r in runs]).T  # bins x runs
        # A column per run and an empty one in each gap between neighbours.
        gaps = np.full((density.shape[0], 2 * len(runs) - 1), np.nan)
        gaps[:, ::2] = density
        density = gaps
        positive = density[np.isfinite(density) & (density > 0)]
        norm = colors.LogNorm(vmin=max(positive.min(), positive.max() * 1e-4), vmax=positive.max()) \
            if positive.size else None
        mesh = ax.pcolormesh(a_edges, edges, np.ma.masked_invalid(np.ma.masked_less_equal(density, 0)), norm=norm,
                             cmap="viridis", shading="flat")
        fig.colorbar(mesh, ax=ax, label="probability density")
        ax.set_xlabel("A / d")
        ax.set_ylabel(title)
        if q == "q6":
            for ref, name in [(0.485, "hcp"), (0.575, "fcc")]:
                ax.axhline(ref, color="white", lw=0.6, ls=":")
                ax.text(a_edges[-1], ref, " " + name, va="center", fontsize=7)
        else:
            ax.set_ylim(-0.5, 14.5)
    phis = sorted({round(r[0]["phi"], 4) for r in runs})
    fig.suptitle("distributions against A/d, phi = %s" % ", ".join("%g" % x for x in phis))
    for path in save(fig, a.output):
        print(path)


if __name__ == "__main__":
    main()
