#!/usr/bin/python3
"""What a run's label rests on, in two pictures: the phi_loc distribution and
the density profile along x.

    granvdw-analyze observables RUN.h5 --frames -10: -o obs.h5
    scripts/plot_run.py obs.h5 -o run

Left: the local filling fraction's probability density over the frames of the
observables file (log scale: the gas peak near 0 and the plug's dense mode
both show), with random close packing (0.64) and the fcc/hcp crystal (0.7405)
marked and the dense mode's phi_pmax named. Right: the filling fraction
along x averaged over the frames, with the box's mean: a plug beside a gas is
a plateau near its packing above a gas floor, a homogeneous state the mean.
Writes PREFIX.png and PREFIX.pdf.
"""
import plot_common  # noqa: F401  (first: it names the Python that lacks h5py or matplotlib)
import argparse

import h5py
import numpy as np

from plot_common import plt, save

REFERENCES = ((0.64, "RCP 0.64"), (0.7405, "crystal 0.74"))


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("observables", help="HDF5 file of granvdw-analyze observables")
    p.add_argument("-o", "--output", default="run", help="prefix of the PNG and PDF")
    a = p.parse_args()
    with h5py.File(a.observables, "r") as f:
        if "distributions/phi_loc" not in f or "profiles/x" not in f:
            raise SystemExit(f"{a.observables}: not an observables file of granvdw-analyze")
        centers = f["distributions/phi_loc/centers"][()]
        density = f["distributions/phi_loc/density"][()]
        pmax = float(f["distributions/phi_loc/phi_pmax"][()])
        x = f["profiles/x/position"][()]
        phi_x = f["profiles/x/filling_fraction"][()]
        mean = float(np.mean(f["frames/phi"][()]))
        times = f["frames/time"][()]
        d = float(f.attrs["diameter"]) if "diameter" in f.attrs else 70e-6

    fig, (left, right) = plt.subplots(1, 2, figsize=(10, 3.6), constrained_layout=True)
    shown = np.where(density > 0, density, np.nan)
    left.step(centers, shown, where="mid", color="black")
    left.set_yscale("log")
    for value, text in REFERENCES:
        left.axvline(value, color="grey", ls="--", lw=0.8)
        left.text(value, 0.97, " " + text, transform=left.get_xaxis_transform(), va="top", fontsize=8,
                  rotation=90, color="grey")
    title = "phi_loc over %d frames" % len(times)
    if np.isfinite(pmax):
        title += ", dense mode at %.3f" % pmax
    left.set_title(title, fontsize=10)
    left.set_xlabel("local filling fraction phi_loc")
    left.set_ylabel("probability density")
    left.set_xlim(0, 0.8)
    right.plot(x / d, phi_x, color="black", drawstyle="steps-mid")
    right.axhline(mean, color="grey", ls=":", lw=0.8)
    right.text(0.01, mean, " box mean %.3f" % mean, transform=right.get_yaxis_transform(), va="bottom",
               fontsize=8, color="grey")
    right.set_xlabel("x / d")
    right.set_ylabel("filling fraction")
    right.set_title("profile along x, %.3g-%.3g s" % (times[0], times[-1]), fontsize=10)
    right.set_ylim(0, max(0.7, float(np.nanmax(phi_x)) * 1.1))
    for path in save(fig, a.output):
        print(path)


if __name__ == "__main__":
    main()
