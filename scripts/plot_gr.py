#!/usr/bin/python3
"""g(r) of chosen runs (thesis fig. 4.5).

    granvdw-analyze observables RUN.h5 --frames=-20: -o obs.h5     (per run)
    scripts/plot_gr.py obs_a.h5 obs_b.h5 ... -o gr

One curve per observables file, labelled with the A/d and phi of its source
run, against r/d. Writes PREFIX.png and PREFIX.pdf.
"""
import argparse
import os

import h5py

from plot_common import plt, run_parameters, save, source_of


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("observables", nargs="+", help="HDF5 files of granvdw-analyze observables")
    p.add_argument("-o", "--output", default="gr", help="prefix of the PNG and PDF")
    p.add_argument("--ymax", type=float, help="clip the contact peak at this g")
    a = p.parse_args()

    curves = []
    for path in a.observables:
        source = source_of(path)
        label = os.path.basename(path)
        if not os.path.exists(source):
            source = os.path.join(os.path.dirname(os.path.abspath(path)), "..", source)
        if os.path.exists(source):
            par = run_parameters(source)
            label = "A = %g d, phi = %.3g" % (par["A_d"], par["phi"])
        with h5py.File(path, "r") as f:
            d = float(f.attrs["diameter"])
            curves.append((label, f["rdf/r"][()] / d, f["rdf/g"][()]))
    curves.sort()

    fig, ax = plt.subplots(figsize=(6.4, 4.2))
    for label, r, g in curves:
        ax.plot(r, g, lw=1.2, label=label)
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
