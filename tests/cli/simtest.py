"""Shared helpers for the end-to-end tests of granvdw-sim (run by CTest with
Debian's python3, h5py and numpy). The simulator's path comes in
GRANVDW_SIM, the source tree in GRANVDW_SOURCE_DIR."""
import os
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
from tempdir import TempDirTest  # noqa: E402,F401  (re-exported to the CLI tests)

SIM = os.environ["GRANVDW_SIM"]
SOURCE = os.environ["GRANVDW_SOURCE_DIR"]

# A small, quick system: 12 d x 10 d x 10 d at phi = 0.16 (N = 367).
SMALL = [
    "box.lx=12", "box.ly=10", "box.lz=10", "system.filling_fraction=0.16",
    "run.steps=2000", "output.snapshot_every=500", "output.thermo_every=100",
    "output.checkpoint_every=1000",
]


def sim_command(args, overrides=(), config=None, quiet=True):
    """The granvdw-sim command line for the small system plus `overrides`."""
    cmd = [SIM, config or os.path.join(SOURCE, "data", "thesis.toml")] + (["--quiet"] if quiet else [])
    for o in list(SMALL) + list(overrides):
        cmd += ["--set", o]
    return cmd + list(args)


def sim(args, overrides=(), config=None, check=True, **kw):
    """Runs granvdw-sim; returns the CompletedProcess."""
    cmd = sim_command(args, overrides, config)
    p = subprocess.run(cmd, capture_output=True, text=True, **kw)
    if check and p.returncode != 0:
        raise AssertionError(f"{' '.join(cmd)} exited {p.returncode}:\n{p.stderr}")
    return p
