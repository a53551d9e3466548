#!/usr/bin/env python3
"""Writes the simulated half of the labelled phase corpus (corpus.csv).

    tests/analysis/phase/corpus/make_simulated.py SIM [--only NAME...]

Each state is a granvdw-sim state of docs/validation.md: a committed
checkpoint (data/validation/NAME.h5.ckpt) run on for three frames 0.05 s
apart, or three frames of a trajectory of out/validation/ (the reading-L
runs, at several ages). The corpus keeps positions in float32, no
velocities and no energy series: a few hundred kB a state. SIM is the
granvdw-sim to resume checkpoints with.
"""
import argparse
import os
import shutil
import subprocess
import sys
import tempfile

try:
    import h5py
    import numpy as np
except ImportError as e:  # pragma: no cover
    sys.exit(f"make_simulated.py needs h5py and numpy ({e}); Debian: apt-get install python3-h5py")

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.normpath(os.path.join(HERE, "..", "..", "..", ".."))

# name in the corpus: (source, frame indices of a trajectory, or None for a checkpoint)
CHECKPOINTS = [
    "L40-A0.35-h0.20-random",
    "L40-A0.35-h0.25-random",
    "L80-A0.35-h0.20-dt2-seed2",
    "L160-A0.35-h0.20-dt2",
    "L40-A0.40-h0.20-dt2",
    "L40-A0.45-h0.20-dt2-plug40",
    "L40-A0.475-h0.20-dt2-plug40",
    "L40-phi0.20-A0.36-h0.20-dt2",
    "L40-phi0.20-A0.50-h0.20-dt2",
    "L40-phi0.10-A0.46-h0.20-dt2",
    "L40-phi0.10-A0.32-h0.20-dt2",
    "L40-A0.50-h0.14-plug",
    "L40-A0.50-h0.17-plug",
    "L40-A0.50-h0.20-c200-plug",
    "L160-A0.50-h0.10-random",
    "L160-A0.36-h0.10-random",
]
# Seed frames (one frame each) taken as they are, thinned to float32.
SEEDS = [
    "L40-A0.35-h0.20-dt2-step10000000",
    "L40-A0.40-h0.20-dt2-seed2-step20000000",
]
# Frames of running or finished trajectories: corpus name -> (run, time in s).
TRAJECTORIES = {}


def copy_frames(src, dst, frames):
    """The H5MD subset a reader needs: box, the chosen positions, their wall
    positions and the parameters."""
    with h5py.File(src, "r", swmr=True) as f, h5py.File(dst, "w") as g:
        f.copy("h5md", g)
        f.copy("parameters", g)
        g.create_group("particles/all")
        f.copy("particles/all/box", g["particles/all"])
        pos = f["particles/all/position"]
        steps = pos["step"][:]
        frames = [i % len(steps) for i in frames]
        p = g.create_group("particles/all/position")
        p.create_dataset("value", data=np.asarray(pos["value"][frames], dtype=np.float32))
        p["value"].attrs["unit"] = pos["value"].attrs["unit"]
        p.create_dataset("step", data=steps[frames])
        p.create_dataset("time", data=pos["time"][frames])
        p["time"].attrs["unit"] = pos["time"].attrs["unit"]
        w = f["observables/wall_position"]
        wsteps = list(w["step"][:])
        rows = [wsteps.index(s) for s in steps[frames]]
        o = g.create_group("observables/wall_position")
        o.create_dataset("value", data=w["value"][rows])
        o["value"].attrs["unit"] = w["value"].attrs["unit"]
        o.create_dataset("step", data=w["step"][rows])
        o.create_dataset("time", data=w["time"][rows])
        o["time"].attrs["unit"] = w["time"].attrs["unit"]
        # Where the state came from, for a reader of the corpus.
        g.attrs["corpus_source"] = os.path.relpath(src, ROOT)


def from_checkpoint(sim, name, out):
    ckpt = os.path.join(ROOT, "data", "validation", name + ".h5.ckpt")
    with h5py.File(ckpt, "r") as f:
        config = f["config"][()]
        step = int(f.attrs["step"])
    config = config.decode() if isinstance(config, bytes) else config
    with tempfile.TemporaryDirectory() as tmp:
        cfg = os.path.join(tmp, "run.toml")
        with open(cfg, "w") as fh:
            fh.write(config)
        traj = os.path.join(tmp, "run.h5")
        shutil.copy(ckpt, traj + ".ckpt")
        dt = float([line.split("=")[1] for line in config.splitlines() if line.startswith("dt")][0])
        every = round(0.05 / dt)
        subprocess.run([sim, cfg, "-o", traj, "--resume", "--threads", "1", "--quiet",
                        "--set", f"run.steps={step + 3 * every + 1}",
                        "--set", f"output.snapshot_every={every}",
                        "--set", f"output.thermo_every={every}",
                        "--set", "output.checkpoint_every=0",
                        "--set", "output.velocities=false",
                        "--set", "output.double_precision=false"], check=True)
        copy_frames(traj, out, [-3, -2, -1])
    with h5py.File(out, "a") as g:
        g.attrs["corpus_source"] = f"data/validation/{name}.h5.ckpt at step {step}, run on for 0.15 s"


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("sim", help="granvdw-sim")
    ap.add_argument("--only", nargs="*", help="corpus names to (re)make")
    a = ap.parse_args()
    want = set(a.only) if a.only else None
    for name in CHECKPOINTS:
        out = os.path.join(HERE, "sim-" + name + ".h5")
        if want is None or "sim-" + name in want:
            from_checkpoint(a.sim, name, out)
            print(out)
    for name in SEEDS:
        out = os.path.join(HERE, "sim-seed-" + name + ".h5")
        if want is None or "sim-seed-" + name in want:
            copy_frames(os.path.join(ROOT, "data", "validation", "seeds", name + ".h5"), out, [-1])
            print(out)
    for name, (run, t) in TRAJECTORIES.items():
        out = os.path.join(HERE, name + ".h5")
        if want is not None and name not in want:
            continue
        src = os.path.join(ROOT, "out", "validation", run + ".h5")
        with h5py.File(src, "r", swmr=True) as f:
            times = f["particles/all/position/time"][:]
        i = int(np.argmin(np.abs(times - t)))
        copy_frames(src, out, [max(i - 2, 0), max(i - 1, 0), i])
        print(out)


if __name__ == "__main__":
    main()
