#!/usr/bin/python3
"""The phi_loc distribution against time, with the energy beside it (thesis
fig. 5.1).

    granvdw-analyze observables RUN.h5 --frames=: -o obs.h5
    scripts/plot_phi_loc_time.py obs.h5 -o phi_loc_time

Left: total and kinetic energy of the run against time in seconds (the
/thermo series the observables file copies over its frames' range), in the
SI prefix that fits (pJ, nJ, ...); right: each frame's phi_loc distribution
as a row of a heat map, time upwards, with random close packing (RCP, 0.64)
and the fcc/hcp crystal (0.74) marked. Writes PREFIX.png and PREFIX.pdf.
"""
import plot_common  # noqa: F401  (first: it names the Python that lacks h5py or matplotlib)
import argparse

import h5py
import matplotlib.colors as colors
import numpy as np

from plot_common import plain_axis, plt, save, si_scale


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("observables", help="HDF5 file of granvdw-analyze observables over many frames")
    p.add_argument("-o", "--output", default="phi_loc_time", help="prefix of the PNG and PDF")
    a = p.parse_args()

    with h5py.File(a.observables, "r") as f:
        counts = f["distributions/phi_loc/counts"][()].astype(float)
        edges = f["distributions/phi_loc/edges"][()]
        times = f["frames/time"][()]  # s
        energies = {name: (f["thermo/%s/time" % name][()], f["thermo/%s/value" % name][()])
                    for name in ("total_energy", "kinetic_energy") if "thermo/%s" % name in f}
    if len(times) < 2:
        raise SystemExit("%s: needs at least two frames (--frames=: when making it)" % a.observables)
    width = np.diff(edges)
    density = counts / np.maximum(counts.sum(axis=1, keepdims=True), 1) / width
    mid = 0.5 * (times[1:] + times[:-1])
    t_edges = np.concatenate([[times[0] - (mid[0] - times[0])], mid, [times[-1] + (times[-1] - mid[-1])]])

    fig, (ax_e, ax_p) = plt.subplots(1, 2, figsize=(10, 5), sharey=True, gridspec_kw={"width_ratios": [1, 2]},
                                     constrained_layout=True)
    k, unit = si_scale([v for _, v in energies.values()], "J")
    for name, (s, v) in energies.items():
        ax_e.plot(v * k, s, lw=0.8, label=name.replace("_", " "))
    ax_e.set_xlabel("energy (%s)" % unit)
    plain_axis(ax_e.xaxis)
    ax_e.set_ylabel("time (s)")
    if energies:
        ax_e.legend(fontsize=8)
    positive = density[density > 0]
    mesh = ax_p.pcolormesh(edges, t_edges, np.ma.masked_less_equal(density, 0), cmap="magma_r", shading="flat",
                           norm=colors.LogNorm(vmin=max(positive.min(), positive.max() * 1e-3), vmax=positive.max()))
    fig.colorbar(mesh, ax=ax_p, label="probability density")
    for ref, name in ((0.64, "RCP 0.64"), (0.74, "fcc/hcp 0.74")):
        ax_p.axvline(ref, color="grey", lw=0.6, ls=":")
        ax_p.text(ref, 1.005, name, transform=ax_p.get_xaxis_transform(), ha="center", va="bottom", fontsize=7)
    ax_p.set_xlabel(r"$\phi_{loc}$")
    ax_p.set_xlim(0, 0.8)
    ax_p.set_ylim(t_edges[0], t_edges[-1])
    for path in save(fig, a.output):
        print(path)


if __name__ == "__main__":
    main()
