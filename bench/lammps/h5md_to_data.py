#!/usr/bin/python3
"""Converts a frame of a granvdw H5MD trajectory into a LAMMPS data file (atom_style sphere).

granvdw-sim started with init.mode = "file" moves the frame so that the bottom
wall is at z = 0 when the run starts; this does the same, so both programs
start from identical positions and velocities with the walls at 0 and L.
The z extent of the LAMMPS box covers the walls' whole stroke.

Usage: h5md_to_data.py CONFIG.toml STATE.h5 OUT.data [--set section.key=value ...] [--frame F]
"""
import argparse
import os
import sys

import h5py
import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from model import Model  # noqa: E402


def read_frame(path, frame):
    with h5py.File(path, "r") as f:
        part = f["particles/all"]
        steps = part["position/step"][:]
        x = part["position/value"][frame].astype(np.float64)
        if "velocity" not in part:
            raise SystemExit(f"{path}: the frame has no velocities (run with output.velocities = true)")
        v = part["velocity/value"][frame].astype(np.float64)
        lx, ly = part["box/edges"][:2]
        walls = f["observables/wall_position"]
        row = np.flatnonzero(walls["step"][:] == steps[frame])
        if row.size != 1:
            raise SystemExit(f"{path}: no wall position for step {steps[frame]}")
        zlo = walls["value"][row[0], 0]
    return x, v, float(lx), float(ly), float(zlo), int(steps[frame])


def write_data(model, path, x, v, lx, ly, source):
    n = len(x)
    margin = model.amplitude + model.d
    ids = np.arange(1, n + 1)
    with open(path, "w") as f:
        f.write(f"granvdw state {source}\n\n{n} atoms\n1 atom types\n\n")
        f.write(f"0 {lx:.17g} xlo xhi\n0 {ly:.17g} ylo yhi\n")
        f.write(f"{-margin:.17g} {model.L + margin:.17g} zlo zhi\n\n")
        f.write("Atoms # sphere\n\n")
        atoms = np.column_stack([ids, np.ones(n), np.full(n, model.d), np.full(n, model.density), x])
        np.savetxt(f, atoms, fmt=["%d", "%d", "%.17g", "%.17g", "%.17g", "%.17g", "%.17g"])
        f.write("\nVelocities\n\n")
        vel = np.column_stack([ids, v, np.zeros((n, 3))])
        np.savetxt(f, vel, fmt=["%d"] + ["%.17g"] * 6)


def convert(model, state, out, frame=-1):
    """Writes frame `frame` of `state` to the data file `out`; returns a one-line summary."""
    x, v, lx, ly, zlo, step = read_frame(state, frame)
    if abs(lx - model.lx) > 1e-6 * model.lx or abs(ly - model.ly) > 1e-6 * model.ly:
        raise SystemExit(f"{state}: box {lx} x {ly} m differs from the configuration's")
    x[:, 0] %= lx  # float32 frames can round a coordinate onto the box edge
    x[:, 1] %= ly
    x[:, 2] -= zlo
    if x[:, 2].min() < 0 or x[:, 2].max() > model.L:
        raise SystemExit(f"{state}: particles outside the wall gap")
    write_data(model, out, x, v, lx, ly, f"{os.path.basename(state)} step {step}")
    return f"{out}: {len(x)} atoms from step {step} of {state}"


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("config")
    ap.add_argument("state")
    ap.add_argument("out")
    ap.add_argument("--set", action="append", default=[], metavar="section.key=value")
    ap.add_argument("--frame", type=int, default=-1, help="frame index (default: the last)")
    args = ap.parse_args()
    print(convert(Model(args.config, args.set), args.state, args.out, args.frame))


if __name__ == "__main__":
    main()
