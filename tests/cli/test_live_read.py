"""A trajectory is read while granvdw-sim writes it (HDF5 SWMR): by
granvdw-analyze and h5py, without disturbing the run; killed runs and files
of older versions (no SWMR) are resumed."""
import json
import os
import shutil
import signal
import subprocess
import sys
import time

import h5py
import numpy as np

from simtest import SOURCE, TempDirTest, sim, sim_command

ANALYZE = os.environ["GRANVDW_ANALYZE"]
LIVE = ["output.snapshot_every=200", "output.thermo_every=100", "output.checkpoint_every=0",
        "output.double_precision=true"]


def superblock_version(path):
    with open(path, "rb") as f:
        head = f.read(9)
    assert head[:8] == b"\x89HDF\r\n\x1a\n", path
    return head[8]


def swmr_frames(path):
    try:
        with h5py.File(path, "r", swmr=True) as f:
            return f["particles/all/position/step"].shape[0]
    except (OSError, KeyError):
        return 0


def contents(path, **kw):
    with h5py.File(path, "r", **kw) as f:
        g = f["particles/all"]
        return {"steps": g["position/step"][()], "pos": g["position/value"][()],
                "vel": g["velocity/value"][()], "estep": f["observables/total_energy/step"][()],
                "energy": f["observables/total_energy/value"][()]}


def analyze(args):
    return subprocess.run([ANALYZE] + args, capture_output=True, text=True)


class LiveRead(TempDirTest):
    def start(self, out, overrides):
        cmd = sim_command(["-o", out], overrides)
        proc = subprocess.Popen(cmd, stderr=subprocess.PIPE, text=True)
        self.addCleanup(lambda: proc.poll() is None and (proc.kill(), proc.communicate()))
        deadline = time.time() + 60
        while swmr_frames(out) < 2:
            self.assertIsNone(proc.poll(), "the simulation ended before writing 2 frames")
            if time.time() > deadline:
                self.fail("the running simulation wrote no frames")
            time.sleep(0.05)
        return proc

    def test_analyse_while_the_simulator_writes(self):
        out = self.path("run.h5")
        proc = self.start(out, ["run.steps=100000000"] + LIVE)
        self.assertEqual(superblock_version(out), 3)
        p = analyze(["observables", out, "--frames", "-1", "-o", self.path("o.h5"), "--json"])
        self.assertEqual(p.returncode, 0, p.stderr)
        self.assertEqual(json.loads(p.stdout)["n_particles"], 367)
        p = analyze(["particles", out, "--frames", "-1", "-o", self.path("p.csv")])
        self.assertEqual(p.returncode, 0, p.stderr)
        with open(self.path("p.csv")) as f:
            self.assertEqual(sum(1 for line in f if line.strip() and line[0].isdigit()), 367)
        live = contents(out, swmr=True)
        self.assertGreaterEqual(len(live["steps"]), 2)
        self.assertTrue(np.all(np.isfinite(live["pos"][: len(live["steps"])])))
        self.assertIsNone(proc.poll(), "the simulation stopped while being read")
        proc.send_signal(signal.SIGTERM)
        _, err = proc.communicate(timeout=60)
        self.assertEqual(proc.returncode, 128 + signal.SIGTERM, err)

        # Closed: a plain reader opens it; it holds every frame seen live and
        # matches, bit for bit, a run of the same steps that nobody read.
        done = contents(out)
        n = len(done["steps"])
        self.assertGreaterEqual(n, len(live["steps"]))
        np.testing.assert_array_equal(done["steps"], np.arange(n) * 200)
        np.testing.assert_array_equal(done["pos"][: len(live["steps"])], live["pos"][: len(live["steps"])])
        ref = self.path("ref.h5")
        sim(["-o", ref], ["run.steps=%d" % done["steps"][-1]] + LIVE)
        want = contents(ref)
        for key in want:
            np.testing.assert_array_equal(done[key][: len(want[key])], want[key], key)
        self.assertEqual(len(want["steps"]), n)
        p = analyze(["observables", out, "--frames", "-1", "-o", self.path("o2.h5"), "--json"])
        self.assertEqual(p.returncode, 0, p.stderr)

    def test_resume_after_sigkill(self):
        out = self.path("run.h5")
        proc = self.start(out, ["run.steps=100000000", "output.snapshot_every=200",
                                "output.checkpoint_every=400"])
        while not os.path.exists(out + ".ckpt"):
            time.sleep(0.05)
        proc.kill()
        proc.communicate()
        # Left flagged as SWMR-written: granvdw-analyze still reads it.
        p = analyze(["observables", out, "--frames", "-1", "-o", self.path("o.h5"), "--json"])
        self.assertEqual(p.returncode, 0, p.stderr)
        plot = subprocess.run([sys.executable, os.path.join(SOURCE, "scripts", "plot_energy.py"), out,
                               "-o", self.path("energy")], capture_output=True, text=True)
        self.assertEqual(plot.returncode, 0, plot.stderr)
        with h5py.File(out + ".ckpt", "r") as c:
            at = int(c.attrs["step"])
        sim(["-o", out, "--resume"], ["run.steps=%d" % (at + 600), "output.snapshot_every=200",
                                      "output.checkpoint_every=400"])
        steps = contents(out)["steps"]  # a plain reader: closed cleanly
        np.testing.assert_array_equal(steps, np.arange(len(steps)) * 200)
        self.assertEqual(steps[-1], at + 600)

    def test_resume_of_a_file_without_swmr(self):
        # A trajectory of an older version (superblock 0) is appended to in
        # its own format and matches a run done in one go.
        whole, old = self.path("whole.h5"), self.path("old.h5")
        sim(["-o", whole], ["run.steps=800"] + LIVE)
        sim(["-o", self.path("new.h5")], ["run.steps=400"] + LIVE)
        with h5py.File(self.path("new.h5"), "r") as src, h5py.File(old, "w", libver="earliest") as dst:
            for name in src:
                src.copy(src[name], dst, name=name)
        shutil.copy(self.path("new.h5") + ".ckpt", old + ".ckpt")
        self.assertEqual(superblock_version(old), 0)
        sim(["-o", old, "--resume"], ["run.steps=800"] + LIVE)
        self.assertEqual(superblock_version(old), 0)
        a, b = contents(whole), contents(old)
        for key in a:
            np.testing.assert_array_equal(a[key], b[key], key)
