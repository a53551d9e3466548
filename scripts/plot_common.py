"""What the plot_*.py scripts share: saving, run parameters, phase styles."""
import math
import sys

try:
    import h5py
    import matplotlib
except ImportError as missing:  # a python3 first on PATH that is not Debian's
    raise SystemExit(f"{sys.executable} has no {missing.name}: run the scripts with Debian's /usr/bin/python3 "
                     "(their first line names it; scripts/install-deps installs python3-h5py, python3-numpy and "
                     "python3-matplotlib), or install h5py, numpy and matplotlib into this Python")

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

# One marker per phase label (thesis fig. 4.1 colours: aqua RCP-G, orange PC-G).
STYLES = {
    "cluster": dict(marker="s", color="black", label="cluster"),
    "RCP-G": dict(marker="o", color="darkturquoise", label="RCP-G"),
    "PC-G": dict(marker="D", color="darkorange", label="PC-G"),
    "L-G": dict(marker="^", color="purple", label="L-G (no cohesion)"),
    "homogeneous-gas": dict(marker="o", color="white", edgecolors="black", label="homogeneous gas"),
    "homogeneous-liquid": dict(marker="v", color="royalblue", label="homogeneous liquid"),
    "traveling-wave": dict(marker="*", color="crimson", label="traveling wave"),
    "undecided": dict(marker="P", color="gold", label="undecided"),
    "failed": dict(marker="x", color="grey", label="failed"),
}


PREFIXES = [(1, ""), (1e-3, "m"), (1e-6, "\u00b5"), (1e-9, "n"), (1e-12, "p"), (1e-15, "f"), (1e-18, "a")]


def si_scale(values, unit):
    """(factor, "unit with prefix") that puts the largest |value| in [1, 1000):
    axes of J-sized small numbers read 12 pJ, not 1.2e-11 with an offset."""
    import numpy as np
    top = max((float(np.nanmax(np.abs(v))) for v in values if np.size(v)), default=0.0)
    for factor, prefix in PREFIXES:
        if top >= factor or factor == PREFIXES[-1][0]:
            return 1 / factor, prefix + unit
    return 1.0, unit


def plain_axis(axis):
    """No offset and no power-of-ten multiplier on an axis (values already scaled)."""
    axis.get_major_formatter().set_useOffset(False)
    axis.get_major_formatter().set_scientific(False)


def save(fig, prefix):
    """PREFIX.png and PREFIX.pdf; returns their paths."""
    paths = [prefix + ".png", prefix + ".pdf"]
    fig.savefig(paths[0], dpi=150, bbox_inches="tight")
    fig.savefig(paths[1], bbox_inches="tight")
    plt.close(fig)
    return paths


def open_trajectory(path):
    """A granvdw-sim trajectory, also one still being written (or left by a
    killed run): those are read as HDF5 SWMR files."""
    try:
        return h5py.File(path, "r")
    except OSError:
        return h5py.File(path, "r", swmr=True)


def run_parameters(path):
    """A/d, phi (from N, as the table has it), eps and the diameter of a
    granvdw-sim trajectory, from its /parameters attributes."""
    with open_trajectory(path) as f:
        par = f["parameters"]
        d = float(par["particles"].attrs["diameter"])
        n = f["particles/all/position/value"].shape[1]
        box = par["box"].attrs
        volume = float(box["lx"]) * float(box["ly"]) * float(box["lz"]) * d ** 3
        return {
            "A_d": float(par["drive"].attrs["amplitude"]),
            "phi": n * math.pi / 6 * d ** 3 / volume,
            "eps": float(par["contact"].attrs["restitution"]),
            "d": d,
            "n": n,
        }


def source_of(observables_path):
    """The trajectory an observables file of granvdw-analyze was made from."""
    with h5py.File(observables_path, "r") as f:
        s = f.attrs["source"]
        return s.decode() if isinstance(s, bytes) else str(s)
