#!/usr/bin/python3
"""Writes the shifted van der Waals force (docs/model.md 2.2) as a LAMMPS pair_style table.

The table is spaced in r^2 (keyword RSQ) with exactly the N that in.granvdw
gives pair_style table: LAMMPS then looks its values up where they were
written and interpolates only linearly between them, instead of re-splining
them onto its own grid (a spline would ring at the kink at contact). The
inner limit is moved slightly so that contact, r = d, is a knot, and lies far
enough inside (0.8 d by default) that no overlap reaches it; the force there
is the overlap plateau A_s c^2/d^2.

Usage: make_table.py CONFIG.toml OUT.table [--set section.key=value ...] [--n N] [--inner R/d]
"""
import argparse
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from model import Model  # noqa: E402


def write_table(model, path, n, inner):
    d, rhi = model.d, model.r_cut
    # Knot i0 at r = d exactly: rsq_i = rlo^2 + i (rhi^2 - rlo^2) / (n - 1).
    i0 = round((n - 1) * (d * d - (inner * d) ** 2) / (rhi * rhi - (inner * d) ** 2))
    rlo = math.sqrt((d * d * (n - 1) - i0 * rhi * rhi) / (n - 1 - i0))
    step = (rhi * rhi - rlo * rlo) / (n - 1)
    with open(path, "w") as f:
        f.write(f"# granvdw shifted vdW: A_s = {model.A_s:.10e} J m, d/c = {model.a:.6e} m, "
                f"range {model.h_cut:.6e} m, U0 = {model.U0:.6e} J\n")
        f.write("# force > 0 is repulsive in LAMMPS: the attraction is negative\n\n")
        f.write(f"VDW\nN {n} RSQ {rlo:.17g} {rhi:.17g}\n\n")
        for i in range(n):
            r = math.sqrt(rlo * rlo + i * step)
            h = r - d
            f.write(f"{i + 1} {r:.17g} {model.vdw_energy(h):.17g} {-model.vdw_force(h):.17g}\n")
    return rlo


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("config")
    ap.add_argument("out")
    ap.add_argument("--set", action="append", default=[], metavar="section.key=value")
    ap.add_argument("--n", type=int, default=20001, help="table points (default 20001)")
    ap.add_argument("--inner", type=float, default=0.8, help="inner limit in d (default 0.8)")
    args = ap.parse_args()
    model = Model(args.config, args.set)
    rlo = write_table(model, args.out, args.n, args.inner)
    print(f"{args.out}: {args.n} points, r = {rlo / model.d:.6f} d .. {model.r_cut / model.d:.6f} d")


if __name__ == "__main__":
    main()
