#!/usr/bin/python3
"""Markdown rows of docs/validation.md from validation trajectories and their thesis points.

For each run named in data/validation/runs.csv (name, series, thesis) whose
trajectory out/validation/NAME.h5 exists, runs `granvdw-analyze classify
--json` on its last frames and prints one row per run, grouped by series:
box, A, h0, start, seed, steps, simulated time, label (margin, steady?), gas fraction, phi_pmax of
the dense mode and of the whole distribution, the fcc/hcp q6 peak weights,
Z at r_c and at the first g(r) minimum, xi = 12 clusters, and the thesis's
observation beside it.

    data/validation/table.py [--runs data/validation/runs.csv] [--spacing-time 0.25] [--last 6] [--only NAME]...
"""
import argparse
import csv
import json
import os
import subprocess
import sys

import h5py

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
HEADER = ("| run | box (d) | A/d | h0 (nm) | start | seed | steps | time (s) | label (margin) | gas "
          "| phi_pmax dense / all | q6 peaks hcp / fcc | Z r_c / g(r) min | xi=12 clusters (largest) | thesis |")


def open_run(path):
    # A running simulation writes SWMR; a finished or stopped one may not.
    try:
        return h5py.File(path, "r", locking=False, swmr=True)
    except OSError:
        return h5py.File(path, "r", locking=False)


def run_parameters(path):
    with open_run(path) as f:
        p = f["parameters"]
        box = p["box"].attrs
        init = p["init"].attrs
        start = init["mode"].decode() if isinstance(init["mode"], bytes) else str(init["mode"])
        steps = int(f["particles/all/position/step"][-1])
        time = float(f["particles/all/position/time"][-1])
        return {"box": f"{box['lx']:g} x {box['ly']:g}", "h0": p["vdw"].attrs["h0"] * 1e9,
                "start": "plug" if start == "file" else start, "seed": int(init["seed"]), "steps": steps,
                "time": time}


def classify(analyze, path, spacing, last):
    cmd = [analyze, "classify", path, "--json", "--threads", "1", "--spacing-time", str(spacing), "--last", str(last)]
    out = subprocess.run(cmd, capture_output=True, text=True)
    if out.returncode != 0:
        sys.exit(f"table.py: {' '.join(cmd)} failed: {out.stderr.strip()}")
    return json.loads(out.stdout)


def row(name, thesis, par, c):
    e = c["evidence"]
    steady = "" if c["steady"]["steady"] else ", not steady"
    a = c["parameters"]["A_d"]
    amplitude = f"{a:.2f}" if abs(a - round(a, 2)) < 1e-9 else f"{a:.3f}"  # 0.50, 0.475
    return (f"| {name} | {par['box']} | {amplitude} | {par['h0']:.2f} "
            f"| {par['start']} | {par['seed']} "
            f"| {par['steps']:.3g} | {par['time']:.3g} | {c['label']} ({c['margin']:.2f}{steady}) "
            f"| {e['gas_fraction']:.3f} "
            f"| {e['phi_pmax']:.3f} / {e['phi_pmax_all']:.3f} "
            f"| {e['q6_hcp']['weight']:.2f} / {e['q6_fcc']['weight']:.2f} "
            f"| {e['z_dense']:.1f} / {e['z_gmin_dense']:.1f} "
            f"| {e['xi12_clusters']} ({e['largest_xi12_cluster']}) | {thesis} |")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--runs", default=os.path.join(ROOT, "data", "validation", "runs.csv"))
    ap.add_argument("--dir", default=os.path.join(ROOT, "out", "validation"))
    ap.add_argument("--analyze", default=os.path.join(ROOT, "build", "analysis", "cli", "granvdw-analyze"))
    ap.add_argument("--spacing-time", type=float, default=0.25, help="seconds between pooled frames")
    ap.add_argument("--last", type=int, default=6, help="frames pooled")
    ap.add_argument("--only", action="append", default=[], metavar="NAME", help="this run only (repeatable)")
    a = ap.parse_args()
    with open(a.runs, newline="") as f:
        runs = [r for r in csv.DictReader(f) if not a.only or r["name"] in a.only]
    unknown = set(a.only) - {r["name"] for r in runs}
    if unknown:
        sys.exit(f"table.py: not in {a.runs}: {', '.join(sorted(unknown))}")
    series = None
    for r in runs:
        path = os.path.join(a.dir, r["name"] + ".h5")
        if not os.path.exists(path):
            print(f"table.py: {path} not found, row skipped", file=sys.stderr)
            continue
        if r["series"] != series:
            series = r["series"]
            print(f"\n**{series}**\n\n{HEADER}\n" + "|---" * (HEADER.count("|") - 1) + "|")
        print(row(r["name"], r["thesis"], run_parameters(path), classify(a.analyze, path, a.spacing_time, a.last)))


if __name__ == "__main__":
    main()
