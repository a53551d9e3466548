#!/usr/bin/env python3
"""Writes the LAMMPS part of the labelled phase corpus (corpus.csv).

    tests/analysis/phase/corpus/make_lammps.py [--lmp lmp] [--sim granvdw-sim]

Each state is a granvdw state run on in LAMMPS with bench/lammps's model of
it (bench/lammps/in.granvdw, the peer of scripts/bench-sim): the seed frames
of data/validation/seeds/ (an RCP plug and a crystallising plug) and a
random gas made by granvdw-sim, 30000 steps of 2e-6 s, a `dump custom` of
id, x, y, z and diameter (SI, ITEM: UNITS) every 10000 steps, gzipped. The
dump interval is a whole number of drive periods, so the walls are at 0 and
L in every frame: corpus.csv gives them as `walls=0:L`.
"""
import argparse
import gzip
import os
import shutil
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.normpath(os.path.join(HERE, "..", "..", "..", ".."))
sys.path.insert(0, os.path.join(ROOT, "bench", "lammps"))
import h5py  # noqa: E402
from h5md_to_data import convert  # noqa: E402
from make_table import write_table  # noqa: E402
from model import Model  # noqa: E402

NTABLE = 20001
# in.granvdw starts its clock a quarter period (2500 steps) on, so that the
# walls move as A sin(w t) from t = 0: frames at 2500 + k 10000 (whole
# periods of 50 Hz at 2e-6 s) have the walls at 0 and L.
STEPS, PERIOD, QUARTER = 30000, 10000, 2500
SEEDS = {
    "lmp-rcp-plug-gas": "L40-A0.35-h0.20-dt2-step10000000",
    "lmp-crystal-plug-gas": "L40-A0.475-h0.20-dt2-plug40-step50000000",
}


def config_of(state, tmp):
    with h5py.File(state, "r") as f:
        text = f["parameters/config"][()]
    path = os.path.join(tmp, "config.toml")
    with open(path, "w") as fh:
        fh.write(text.decode() if isinstance(text, bytes) else text)
    return path


def run_lammps(lmp, state, out, tmp):
    model = Model(config_of(state, tmp), ["run.dt=2e-6"])
    data, table = os.path.join(tmp, "state.data"), os.path.join(tmp, "vdw.table")
    convert(model, state, data)
    write_table(model, table, NTABLE, 0.8)
    with open(os.path.join(ROOT, "bench", "lammps", "in.granvdw")) as f:
        script = f.read()
    # The dump before the run, frames at whole drive periods (walls at 0 and L).
    dump = (f"dump corpus all custom {QUARTER} {tmp}/corpus.dump id x y z diameter\n"
            "dump_modify corpus units yes sort id\n")
    script = script.replace("run             ${steps}", dump + "run             ${steps}")
    inp = os.path.join(tmp, "in.corpus")
    with open(inp, "w") as f:
        f.write(script)
    v = {"data": data, "table": table, "ntable": NTABLE, "kn": model.k, "gpair": model.lammps_gamma_pair(),
         "gwall": model.lammps_gamma_wall(), "rc": model.r_cut, "amp": model.amplitude, "period": model.period,
         "gap": model.L, "dt": model.dt, "steps": STEPS, "thermo": STEPS, "skin": 0.1 * model.d, "newton": "on"}
    cmd = [lmp, "-in", inp, "-log", "none", "-screen", "none"]
    for k, val in v.items():
        cmd += ["-var", k, repr(val) if isinstance(val, float) else str(val)]
    subprocess.run(cmd, check=True, cwd=tmp)
    # The frames at whole periods after the start (not the granvdw state itself).
    # LAMMPS writes ITEM: UNITS once, before the first frame.
    with open(os.path.join(tmp, "corpus.dump")) as f:
        head, *frames = f.read().split("ITEM: TIMESTEP\n")
    keep = [fr for fr in frames if (int(fr.split()[0]) - QUARTER) % PERIOD == 0]
    with gzip.open(out, "wt") as f:
        f.write(head + "".join("ITEM: TIMESTEP\n" + fr for fr in keep[1:]))
    return model.L


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--lmp", default="lmp")
    ap.add_argument("--sim", default=os.path.join(ROOT, "build", "sim", "granvdw-sim"))
    a = ap.parse_args()
    if not shutil.which(a.lmp):
        sys.exit(f"make_lammps.py: {a.lmp} not found (Debian: apt-get install lammps)")
    with tempfile.TemporaryDirectory() as tmp:
        gas = os.path.join(tmp, "gas.h5")
        subprocess.run([a.sim, os.path.join(ROOT, "data", "thesis.toml"), "-o", gas, "--quiet", "--threads", "1",
                        "--set", "box.lx=40", "--set", "drive.amplitude=0.60", "--set", "run.dt=2e-6",
                        "--set", "run.steps=5000", "--set", "output.snapshot_every=5000",
                        "--set", "output.double_precision=true"], check=True)
        states = dict(SEEDS)
        states["lmp-gas"] = None
        for name, seed in states.items():
            state = gas if seed is None else os.path.join(ROOT, "data", "validation", "seeds", seed + ".h5")
            out = os.path.join(HERE, name + ".dump.gz")
            L = run_lammps(a.lmp, state, out, tmp)
            print(f"{out}: walls=0:{L:.10g}")


if __name__ == "__main__":
    main()
