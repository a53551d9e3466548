#!/usr/bin/python3
"""The energy-scale map ln(T_g / U_vdw) over (A/d, phi) (thesis fig. 3.5).

    granvdw-analyze predict data/thesis.toml -o energy_scale.csv
    scripts/plot_energy_scale.py energy_scale.csv -o energy_scale

Filled where -1 <= ln(T_g/U_vdw) <= 1, the region where cohesion competes
with the drive; contour lines over the whole map. Writes PREFIX.png and
PREFIX.pdf.
"""
import plot_common  # noqa: F401  (first: it names the Python that lacks h5py or matplotlib)
import argparse

import numpy as np

from plot_common import plt, save


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("map", help="CSV of granvdw-analyze predict")
    p.add_argument("-o", "--output", default="energy_scale", help="prefix of the PNG and PDF")
    a = p.parse_args()

    m = np.genfromtxt(a.map, delimiter=",", names=True)
    amps, fills = np.unique(m["A_d"]), np.unique(m["phi"])
    z = m["ln_ratio"].reshape(len(fills), len(amps))
    fig, ax = plt.subplots(figsize=(6.4, 4.8), constrained_layout=True)
    # contourf leaves values outside its levels unfilled: only -1..1 shows.
    filled = ax.contourf(amps, fills, z, levels=np.linspace(-1, 1, 11), cmap="RdBu_r")
    fig.colorbar(filled, ax=ax, label=r"$\ln(T_g / U_{vdW})$")
    lines = ax.contour(amps, fills, z, levels=np.arange(-4, 5), colors="grey", linewidths=0.5)
    ax.clabel(lines, fmt="%d", fontsize=7)
    ax.set_xlabel("A / d")
    ax.set_ylabel(r"$\bar\phi$")
    ax.set_title("U_vdW = %.3g J" % m["U_vdw"][0])
    for path in save(fig, a.output):
        print(path)


if __name__ == "__main__":
    main()
