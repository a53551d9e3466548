"""Run control of granvdw-sim: no overwriting, resume bit for bit, clean
checkpoint on SIGINT/SIGTERM, readable file after SIGKILL."""
import os
import signal
import subprocess
import time
import unittest

import h5py
import numpy as np

from simtest import SIM, SOURCE, TempDirTest, sim, sim_command

FULL = ["run.steps=4000", "output.double_precision=true"]


def frames(path):
    with h5py.File(path, "r") as f:
        g = f["particles/all"]
        return (g["position/step"][()], g["position/value"][()], g["velocity/value"][()],
                f["observables/total_energy/value"][()], f["observables/total_energy/step"][()])


class RunControl(TempDirTest):
    def assert_same_run(self, a, b):
        for x, y in zip(frames(a), frames(b)):
            np.testing.assert_array_equal(x, y)

    def test_refuses_to_overwrite_without_force(self):
        out = self.path("run.h5")
        sim(["-o", out], ["run.steps=10"])
        before = os.path.getmtime(out), os.path.getsize(out)
        p = sim(["-o", out], ["run.steps=10"], check=False)
        self.assertNotEqual(p.returncode, 0)
        self.assertIn(out, p.stderr)
        self.assertIn("--force", p.stderr)
        self.assertEqual((os.path.getmtime(out), os.path.getsize(out)), before)
        sim(["-o", out, "--force"], ["run.steps=10"])

    def test_resume_extends_a_finished_run_bit_for_bit(self):
        whole, split = self.path("whole.h5"), self.path("split.h5")
        sim(["-o", whole], FULL)
        sim(["-o", split], FULL[1:] + ["run.steps=1500"])
        sim(["-o", split, "--resume"], FULL)
        self.assert_same_run(whole, split)

    def test_output_cadence_does_not_change_the_trajectory(self):
        # Measured steps take another path through the kernels than the fused
        # force-and-move step: the final state must not see which steps were.
        runs = {"often": ["output.thermo_every=7", "output.snapshot_every=3"],
                "rare": ["output.thermo_every=1000", "output.snapshot_every=0"],
                "default": []}
        for name, cadence in runs.items():
            sim(["-o", self.path(name + ".h5")], ["drive.amplitude=0.6"] + cadence)
        states = {}
        for name in runs:
            with h5py.File(self.path(name + ".h5.ckpt"), "r") as c:
                states[name] = {k: c[k][()] for k in c if c[k].dtype.kind in "fiu"}
        self.assertIn("dissipated", states["default"])
        for name in ("often", "rare"):
            self.assertEqual(states[name].keys(), states["default"].keys())
            for k, v in states["default"].items():
                np.testing.assert_array_equal(states[name][k], v, err_msg=f"{name}: {k}")
        self.assertGreater(np.sum(states["default"]["dissipated"]), 0)

    def test_resume_refuses_changed_physics(self):
        out = self.path("run.h5")
        sim(["-o", out], ["run.steps=100"])
        p = sim(["-o", out, "--resume"], ["run.steps=200", "contact.restitution=0.8"], check=False)
        self.assertNotEqual(p.returncode, 0)
        self.assertIn("contact.restitution", p.stderr)

    def test_progress_lines_into_a_log(self):
        # stderr is a pipe here, as in a SLURM job: plain lines at the
        # interval asked for, none by default within a short run.
        out = self.path("run.h5")
        base = sim_command(["-o", out, "--force"],
                           ["run.steps=20000", "output.snapshot_every=20000", "output.thermo_every=20000"],
                           quiet=False)
        p = subprocess.run(base + ["--progress-every", "0.001"], capture_output=True, text=True, check=True)
        lines = [line for line in p.stderr.splitlines() if line.startswith("progress: step ")]
        self.assertGreaterEqual(len(lines), 1, p.stderr)
        self.assertIn("particle-steps/s", lines[0])
        self.assertIn("ETA", lines[0])
        self.assertNotIn("\r", p.stderr)
        p = subprocess.run(base, capture_output=True, text=True, check=True)
        self.assertNotIn("progress:", p.stderr)

    def interrupt(self, out, sig, overrides):
        cmd = sim_command(["-o", out], overrides)
        proc = subprocess.Popen(cmd, stderr=subprocess.PIPE, text=True)
        deadline = time.time() + 60
        while time.time() < deadline:  # wait until a few frames are on disk
            time.sleep(0.2)
            try:
                with h5py.File(out, "r", swmr=True) as f:  # the running file
                    if f["particles/all/position/step"].shape[0] >= 3:
                        break
            except (OSError, KeyError):
                pass
        proc.send_signal(sig)
        _, err = proc.communicate(timeout=60)
        return proc.returncode, err

    def test_sigterm_checkpoints_and_resume_matches(self):
        whole, cut = self.path("whole.h5"), self.path("cut.h5")
        long = ["run.steps=200000", "output.snapshot_every=2000", "output.double_precision=true",
                "output.checkpoint_every=0"]
        rc, err = self.interrupt(cut, signal.SIGTERM, long)
        self.assertEqual(rc, 128 + signal.SIGTERM, err)
        self.assertIn("checkpoint written", err)
        with h5py.File(cut + ".ckpt", "r") as c:
            stop = int(c.attrs["step"])
        self.assertGreater(stop, 0)
        self.assertLess(stop, 200000)
        # Finish both at the same length: the interrupted one through --resume.
        end = ["run.steps=%d" % (stop + 3000)] + long[1:]
        sim(["-o", cut, "--resume"], end)
        sim(["-o", whole], end)
        self.assert_same_run(whole, cut)

    def test_sigint_also_checkpoints(self):
        out = self.path("run.h5")
        rc, err = self.interrupt(out, signal.SIGINT, ["run.steps=500000", "output.snapshot_every=1000"])
        self.assertEqual(rc, 128 + signal.SIGINT, err)
        self.assertTrue(os.path.exists(out + ".ckpt"))

    def test_file_stays_readable_after_sigkill(self):
        out = self.path("run.h5")
        rc, _ = self.interrupt(out, signal.SIGKILL, ["run.steps=500000", "output.snapshot_every=500"])
        self.assertEqual(rc, -signal.SIGKILL)
        # Still flagged as being SWMR-written: a SWMR reader opens it (a plain
        # one needs `h5clear -s` first), as does granvdw-analyze.
        with h5py.File(out, "r", swmr=True) as f:
            steps = f["particles/all/position/step"][()]
            pos = f["particles/all/position/value"][: len(steps)]
            self.assertGreaterEqual(len(steps), 3)
            np.testing.assert_array_equal(steps, np.arange(len(steps)) * 500)
            # Every frame that the step dataset announces is complete.
            self.assertTrue(np.all(np.isfinite(pos)))


class BadConfigs(TempDirTest):
    """Each file in data/bad-configs names, in a '# expect:' line, the text the
    error must contain; the run must fail and write nothing."""

    def test_corpus(self):
        corpus = os.path.join(SOURCE, "data", "bad-configs")
        files = sorted(f for f in os.listdir(corpus) if f.endswith(".toml"))
        self.assertGreaterEqual(len(files), 8)
        for name in files:
            path = os.path.join(corpus, name)
            with open(path) as fh:
                expect = [line.split(":", 1)[1].strip() for line in fh if line.startswith("# expect:")]
            self.assertTrue(expect, name + " has no '# expect:' line")
            out = self.path(name + ".h5")
            with self.subTest(config=name):
                p = subprocess.run([SIM, path, "-o", out, "--quiet"], capture_output=True, text=True)
                self.assertNotEqual(p.returncode, 0, name)
                for e in expect:
                    self.assertIn(e, p.stderr, name)
                self.assertFalse(os.path.exists(out), name + " wrote a trajectory")
                self.assertFalse(os.path.exists(out + ".ckpt"), name + " wrote a checkpoint")


if __name__ == "__main__":
    unittest.main()
