#!/usr/bin/python3
"""g(r) of chosen runs (thesis fig. 4.5).

    granvdw-analyze observables RUN.h5 --frames=-20: -o obs.h5     (per run)
    scripts/plot_gr.py obs_a.h5 obs_b.h5 ... -o gr

One curve per observables file, labelled with the A/d and phi of its source
run (or --label, one per file in order: then in that order), against r/d.
Writes PREFIX.png and PREFIX.pdf.

g(r) is normalised by an ideal gas spread uniformly over the slab
(analysis/density/rdf.hpp). A vibrated gas is not uniform in z: it is
denser in some layers, so its pairs at a few diameters outnumber the
uniform gas's by <n(z)^2> / <n(z)>^2, and g levels off there, not at 1 (1.1
to 1.2 for the demo gas). That level, from the observables' z profile, is
drawn dashed in the curve's colour.
"""
import plot_common  # noqa: F401  (first: it names the Python that lacks h5py or matplotlib)
import argparse
import os

import h5py

from plot_common import plt, run_parameters, save, source_of


def z_plateau(f, d):
    """<n^2> / <n>^2 over the accessible slab from the z profile's counts (the
    Poisson part of the squares taken off); None without a z profile."""
    if "profiles/z/counts" not in f:
        return None
    c = f["profiles/z/counts"][()].astype(float)
    z = f["profiles/z/position"][()]
    gap = float(f["frames/wall_top"][()].mean() - f["frames/wall_bottom"][()].mean())
    inside = c[(z > d / 2) & (z < gap - d / 2)]
    if inside.size == 0 or inside.mean() <= 0:
        return None
    return float(((inside ** 2).mean() - inside.mean()) / inside.mean() ** 2)


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("observables", nargs="+", help="HDF5 files of granvdw-analyze observables")
    p.add_argument("-o", "--output", default="gr", help="prefix of the PNG and PDF")
    p.add_argument("--ymax", type=float, help="clip the contact peak at this g")
    p.add_argument("--label", action="append", default=[],
                   help="legend of the next file, in their order (repeatable; default: A/d and phi of its run)")
    a = p.parse_args()
    if len(a.label) > len(a.observables):
        p.error("more --label than files")

    curves = []
    for k, path in enumerate(a.observables):
        source = source_of(path)
        label = os.path.basename(path)
        if not os.path.exists(source):
            source = os.path.join(os.path.dirname(os.path.abspath(path)), "..", source)
        if os.path.exists(source):
            par = run_parameters(source)
            label = "A = %g d, phi = %.3g" % (par["A_d"], par["phi"])
        if k < len(a.label):
            label = a.label[k]
        with h5py.File(path, "r") as f:
            d = float(f.attrs["diameter"])
            curves.append((label, f["rdf/r"][()] / d, f["rdf/g"][()], z_plateau(f, d)))
    if not a.label:
        curves.sort(key=lambda c: c[0])

    fig, ax = plt.subplots(figsize=(6.4, 4.2))
    for label, r, g, plateau in curves:
        line, = ax.plot(r, g, lw=1.2, label=label)
        if plateau is not None:
            ax.axhline(plateau, color=line.get_color(), lw=0.8, ls="--",
                       label=r"$\langle n(z)^2\rangle/\langle n(z)\rangle^2$ = %.3f" % plateau)
    ax.axhline(1, color="grey", lw=0.6, ls=":")
    if a.ymax:
        ax.set_ylim(top=a.ymax)
    # The split second peak of random close packing (thesis 4.2.2).
    for ref, name in [(3 ** 0.5, r"$\sqrt{3}$"), (2.0, "2")]:
        ax.axvline(ref, color="grey", lw=0.5, ls="--")
        ax.text(ref, ax.get_ylim()[1], name, ha="center", va="bottom", fontsize=7)
    ax.set_xlabel("r / d")
    ax.set_ylabel("g(r)")
    ax.legend(fontsize=8)
    for path in save(fig, a.output):
        print(path)


if __name__ == "__main__":
    main()
