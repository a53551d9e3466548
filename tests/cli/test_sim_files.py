"""The simulator's files under stress: corrupt or foreign checkpoints are
refused before the trajectory is touched, the runtime guard stops a run that
leaves the model, and full disks, read-only or missing directories and
concurrent runs give one clear error line and leave the earlier files as they
were."""
import glob
import hashlib
import os
import re
import shutil
import signal
import subprocess
import sys
import time
import unittest

import h5py
import numpy as np

from simtest import TempDirTest, sim, sim_command

# Short runs in float64: resumed frames compare bit for bit.
SHORT = ["run.steps=200", "output.snapshot_every=100", "output.thermo_every=100",
         "output.checkpoint_every=0", "output.double_precision=true"]
LONGER = ["run.steps=400"] + SHORT[1:]


def sha(path):
    with open(path, "rb") as f:
        return hashlib.sha256(f.read()).hexdigest()


def error_line(test, p):
    """The run failed with exit 1 (no crash) and exactly one error line."""
    test.assertEqual(p.returncode, 1, p.stderr)
    lines = p.stderr.strip().splitlines()
    test.assertEqual(len(lines), 1, p.stderr)
    test.assertTrue(lines[0].startswith("error: "), p.stderr)
    return lines[0]


def no_temporaries(test, directory):
    test.assertEqual(glob.glob(os.path.join(directory, "*.tmp")), [])


# Each case: (name, how to spoil a good checkpoint opened with h5py, text the
# error must contain). The good checkpoint is at step 200 of SHORT, N = 367.
def _set(name, fn):
    def edit(f):
        v = f[name][()]
        fn(v)
        del f[name]
        f[name] = v
    return edit


FIELDS = ["x", "y", "z", "vx", "vy", "vz", "ax", "ay", "az", "dissipated", "wall_work", "ref_x", "ref_y",
          "ref_z", "id"]


def _drop_last(f):  # particle N-1 removed: ids still a permutation, of 0..N-2
    keep = f["id"][()] != f["id"][()].max()
    for k in FIELDS:
        v = f[k][()]
        del f[k]
        f[k] = v[keep]


def _replace(name, value):
    def edit(f):
        del f[name]
        f[name] = value
    return edit


def _set_attr(name, value):
    def edit(f):
        f.attrs[name] = np.int64(value)
    return edit


def _del(name):
    def edit(f):
        del f[name]
    return edit


def _del_attr(name):
    def edit(f):
        del f.attrs[name]
    return edit


def _config(text):
    def edit(f):
        del f["config"]
        f["config"] = np.bytes_(text)
    return edit


def _lift(dz):  # z of one particle moved by dz diameters
    return _set("z", lambda v: v.__setitem__(0, v[0] + dz * 70e-6))


BAD_CHECKPOINTS = [
    ("id_out_of_range", _set("id", lambda v: v.__setitem__(0, 367 + 5)), "out of range"),
    ("id_huge", _set("id", lambda v: v.__setitem__(3, 4000000000)), "out of range"),
    ("id_duplicate", _set("id", lambda v: v.__setitem__(1, v[0])), "appears twice"),
    ("id_missing", _set("id", lambda v: v.__setitem__(np.argmax(v == 0), 1)), "appears twice"),
    ("id_short", _replace("id", np.arange(366, dtype=np.uint32)), "dataset id has 366 values"),
    ("x_nan", _set("x", lambda v: v.__setitem__(5, np.nan)), "non-finite x"),
    ("vz_inf", _set("vz", lambda v: v.__setitem__(7, np.inf)), "non-finite vz"),
    ("az_nan", _set("az", lambda v: v.__setitem__(2, np.nan)), "non-finite az"),
    ("wall_work_inf", _set("wall_work", lambda v: v.__setitem__(2, -np.inf)), "non-finite wall_work"),
    ("ref_x_nan", _set("ref_x", lambda v: v.__setitem__(9, np.nan)), "non-finite ref_x"),
    ("below_bottom_wall", _lift(-30), "outside the walls at step 200"),
    ("above_top_wall", _lift(+30), "outside the walls at step 200"),
    ("x_outside_box", _set("x", lambda v: v.__setitem__(0, -1e-3)), "outside the box"),
    ("negative_step", _set_attr("step", -5), "negative"),
    ("step_beyond_run", _set_attr("step", 10**6), "beyond run.steps"),
    ("missing_vx", _del("vx"), "missing dataset vx"),
    ("missing_step", _del_attr("step"), "missing step attribute"),
    ("config_garbage", _config("this is = not [ toml"), ".ckpt"),
    ("n_differs_from_trajectory", _drop_last, "has 367 per frame"),
]


class BadCheckpoints(TempDirTest):
    """Every spoiled checkpoint is refused with one line naming it; neither
    the trajectory nor the checkpoint changes."""

    @classmethod
    def setUpClass(cls):
        cls._base = TempDirTest()
        cls._base.setUp()
        d = cls._base.dir
        cls.good = os.path.join(d, "good.h5")
        sim(["-o", cls.good], SHORT)
        # Another run of the same system (seed 2) for the foreign-trajectory case.
        cls.other = os.path.join(d, "other.h5")
        sim(["-o", cls.other], SHORT + ["init.seed=2"])
        # A run stopped at step 50: the frame of step 0 only.
        cls.early = os.path.join(d, "early.h5")
        sim(["-o", cls.early], SHORT + ["run.steps=50"])

    @classmethod
    def tearDownClass(cls):
        cls._base.tearDown()

    def copy(self, traj_from, ckpt_from, name):
        out = self.path(name + ".h5")
        shutil.copy(traj_from, out)
        shutil.copy(ckpt_from + ".ckpt", out + ".ckpt")
        return out

    def refused(self, out, expect, overrides=()):
        before = sha(out), sha(out + ".ckpt")
        p = sim(["-o", out, "--resume"], LONGER + list(overrides), check=False)
        line = error_line(self, p)
        self.assertIn(expect, line)
        self.assertEqual((sha(out), sha(out + ".ckpt")), before, "a refused resume changed a file")
        no_temporaries(self, self.dir)
        return line

    def test_corpus(self):
        self.assertGreaterEqual(len(BAD_CHECKPOINTS), 12)
        for name, spoil, expect in BAD_CHECKPOINTS:
            with self.subTest(case=name):
                out = self.copy(self.good, self.good, name)
                with h5py.File(out + ".ckpt", "r+") as f:
                    spoil(f)
                line = self.refused(out, expect)
                self.assertIn(out + ".ckpt", line)

    def test_not_hdf5(self):
        out = self.copy(self.good, self.good, "garbage")
        with open(out + ".ckpt", "wb") as f:
            f.write(b"\0not an HDF5 file" * 100)
        self.assertIn(out + ".ckpt", self.refused(out, "cannot open checkpoint"))

    def test_another_runs_trajectory(self):
        # The checkpoint of seed 2 onto the trajectory of seed 1, resumed with seed 2's config.
        out = self.copy(self.good, self.other, "foreign")
        line = self.refused(out, "belongs to another run", ["init.seed=2"])
        self.assertIn("init.seed", line)
        self.assertIn(out + ".ckpt", line)

    def test_trajectory_ends_too_early(self):
        out = self.copy(self.early, self.good, "gap")
        self.assertIn("rows in between would be missing", self.refused(out, out + ".ckpt"))

    def test_checkpoint_before_the_trajectory(self):
        # The trajectory was continued into a new file at step 200; the
        # checkpoint of the run stopped at step 50 predates it.
        newer = self.path("newer.h5")
        shutil.copy(self.good + ".ckpt", newer + ".ckpt")
        sim(["-o", newer, "--resume"], LONGER)
        out = self.copy(newer, self.early, "before")
        self.assertIn("before the first frame", self.refused(out, out + ".ckpt"))

    def test_velocities_must_stay(self):
        out = self.copy(self.good, self.good, "novel")
        self.refused(out, "output.velocities", ["output.velocities=false"])


class ResumeIntoNewFile(TempDirTest):
    def test_same_final_frame_as_one_straight_run(self):
        whole, moved = self.path("whole.h5"), self.path("moved.h5")
        sim(["-o", whole], LONGER)
        sim(["-o", moved], SHORT)
        os.remove(moved)  # carried elsewhere as its checkpoint alone
        sim(["-o", moved, "--resume"], LONGER)
        with h5py.File(whole, "r") as a, h5py.File(moved, "r") as b:
            pa, pb = a["particles/all/position"], b["particles/all/position"]
            self.assertEqual(list(pb["step"][()]), [200, 300, 400])
            for part in ["position", "velocity"]:
                va = a["particles/all/%s/value" % part][()]
                vb = b["particles/all/%s/value" % part][()]
                np.testing.assert_array_equal(va[2:], vb)
            self.assertEqual(pa["value"].dtype, np.float64)
            np.testing.assert_array_equal(a["observables/total_energy/value"][2:],
                                          b["observables/total_energy/value"][()])


class RuntimeGuard(TempDirTest):
    # Launch speeds 50 times the wall's: head-on pairs press deeper than 0.25 d
    # within a few tens of steps; every key passes the config validation.
    BLOWUP = ["init.speed=0.5", "run.steps=2000", "output.thermo_every=10", "output.snapshot_every=20",
              "output.checkpoint_every=0", "output.double_precision=true"]

    def test_stops_with_the_last_good_state(self):
        out = self.path("run.h5")
        p = sim(["-o", out], self.BLOWUP, check=False)
        line = error_line(self, p)
        self.assertRegex(line, r"step (\d+): particles? \d+ (and \d+ overlap|overlaps a wall) by [0-9.]+ d")
        step = int(line.split("step ", 1)[1].split(":")[0])
        self.assertGreater(step, 10)
        self.assertIn("last good state (step %d)" % (step - 10), line)
        with h5py.File(out + ".ckpt", "r") as c:
            self.assertEqual(int(c.attrs["step"]), step - 10)
            for k in ["x", "y", "z", "vx", "vy", "vz"]:
                self.assertTrue(np.all(np.isfinite(c[k][()])))
        with h5py.File(out, "r") as f:
            frames = f["particles/all/position/step"][()]
            self.assertTrue(len(frames) > 0 and frames[-1] < step)
            self.assertEqual(f["observables/max_overlap/step"][-1], step - 10)
            self.assertLessEqual(f["observables/max_overlap/value"][-1], 0.25)
        no_temporaries(self, self.dir)
        # The checkpoint is exact: resuming it meets the same fault.
        again = sim(["-o", out, "--resume"], self.BLOWUP, check=False)
        self.assertEqual(error_line(self, again), line)


class FileSystem(TempDirTest):
    """Full disks, odd paths and concurrent runs."""

    def tearDown(self):
        self.doCleanups()  # unmount before the directory goes
        super().tearDown()

    def mount_tmpfs(self, name, options):
        d = self.path(name)
        os.mkdir(d)
        p = subprocess.run(["mount", "-t", "tmpfs", "-o", options, "tmpfs", d], capture_output=True, text=True)
        if p.returncode != 0:
            self.skipTest("cannot mount a tmpfs (needs root): " + p.stderr.strip())
        self.addCleanup(subprocess.run, ["umount", d], capture_output=True)
        return d

    def test_disk_full_during_frames(self):
        d = self.mount_tmpfs("full", "size=2m")
        out = os.path.join(d, "run.h5")
        p = sim(["-o", out], ["run.steps=4000", "output.snapshot_every=1", "output.checkpoint_every=0"],
                check=False)
        line = error_line(self, p)
        self.assertIn("No space left on device", line)
        # Observables are written before the frame of their step: either may meet the full disk.
        m = re.search(r"cannot write the (frame|observables) of step (\d+)", line)
        self.assertTrue(m, line)
        no_temporaries(self, d)
        # The frames before the failure are complete and readable.
        step = int(m.group(2))
        with h5py.File(out, "r") as f:
            steps = f["particles/all/position/step"][()]
            np.testing.assert_array_equal(steps, np.arange(step))
            self.assertTrue(np.all(np.isfinite(f["particles/all/position/value"][: len(steps)])))

    def test_disk_full_keeps_the_last_checkpoint(self):
        d = self.mount_tmpfs("full", "size=2m")
        out = os.path.join(d, "run.h5")
        p = sim(["-o", out], ["run.steps=4000", "output.snapshot_every=1", "output.checkpoint_every=50"],
                check=False)
        line = error_line(self, p)
        self.assertIn("No space left on device", line)
        no_temporaries(self, d)
        with h5py.File(out + ".ckpt", "r") as c:
            kept = int(c.attrs["step"])
        self.assertGreater(kept, 0)
        self.assertIn("of step %d is kept" % kept, line)

    def test_disk_full_from_the_start(self):
        d = self.mount_tmpfs("full", "size=1m")
        st = os.statvfs(d)
        with open(os.path.join(d, "filler"), "wb") as f:
            f.write(b"\0" * (st.f_bavail * st.f_frsize))
        out = os.path.join(d, "run.h5")
        line = error_line(self, sim(["-o", out], SHORT, check=False))
        self.assertIn(out + ": cannot create HDF5 file: No space left on device", line)
        self.assertEqual(os.listdir(d), ["filler"])

    def test_checkpoint_that_does_not_fit(self):
        d = self.mount_tmpfs("full", "size=2m")
        out = os.path.join(d, "run.h5")
        sim(["-o", out], SHORT)
        before = sha(out + ".ckpt")
        size = os.path.getsize(out + ".ckpt")
        st = os.statvfs(d)
        with open(os.path.join(d, "filler"), "wb") as f:  # leave half a checkpoint free
            f.write(b"\0" * max(0, st.f_bavail * st.f_frsize - size // 2))
        p = sim(["-o", out, "--resume"], ["run.steps=300", "output.snapshot_every=0", "output.thermo_every=1000",
                                          "output.checkpoint_every=0", "output.double_precision=true"],
                check=False)
        line = error_line(self, p)
        self.assertIn(out + ".ckpt", line)
        self.assertIn("No space left on device", line)
        self.assertIn("of step 200 is kept", line)
        self.assertEqual(sha(out + ".ckpt"), before)
        no_temporaries(self, d)

    def test_read_only_directory(self):
        if os.geteuid() == 0:
            d = self.mount_tmpfs("ro", "ro,size=1m")
        else:
            d = self.path("ro")
            os.mkdir(d)
            os.chmod(d, 0o555)
        out = os.path.join(d, "run.h5")
        line = error_line(self, sim(["-o", out], SHORT, check=False))
        self.assertIn(out, line)
        self.assertTrue("Read-only file system" in line or "Permission denied" in line, line)
        self.assertEqual(os.listdir(d), [])

    def test_output_is_a_directory(self):
        out = self.path("run.h5")
        os.mkdir(out)
        for extra in ([], ["--force"]):
            line = error_line(self, sim(["-o", out] + extra, SHORT, check=False))
            self.assertIn(out + ": is a directory", line)
        self.assertTrue(os.path.isdir(out))

    def test_missing_directory(self):
        out = self.path("nowhere/run.h5")
        line = error_line(self, sim(["-o", out], SHORT, check=False))
        self.assertIn("does not exist", line)
        self.assertFalse(os.path.exists(self.path("nowhere")))

    def test_cannot_create_names_the_reason(self):
        out = self.path("run.h5")
        os.mkdir(out + ".tmp")  # where the new trajectory is built
        line = error_line(self, sim(["-o", out], SHORT, check=False))
        self.assertIn("cannot create HDF5 file", line)
        self.assertIn("Is a directory", line)

    def test_stale_lock_file_is_reused(self):
        out = self.path("run.h5")
        with open(out + ".lock", "w") as f:
            f.write("12345\n")  # left by a killed run: nobody holds its lock
        sim(["-o", out], SHORT)
        self.assertFalse(os.path.exists(out + ".lock"))

    def start(self, out, overrides):
        cmd = sim_command(["-o", out], overrides)
        proc = subprocess.Popen(cmd, stderr=subprocess.PIPE, text=True)
        self.addCleanup(lambda: proc.poll() is None and (proc.kill(), proc.wait()))
        return proc

    def frames_of_running(self, out):
        env = dict(os.environ)
        code = ("import h5py,sys\nwith h5py.File(sys.argv[1],'r',swmr=True) as f: "
                "print(f['particles/all/position/step'].shape[0])")
        p = subprocess.run([sys.executable, "-c", code, out], capture_output=True, text=True, env=env)
        return int(p.stdout) if p.returncode == 0 and p.stdout.strip() else 0

    def wait_frames(self, out, k):
        deadline = time.time() + 60
        while time.time() < deadline:
            n = self.frames_of_running(out)
            if n >= k:
                return n
            time.sleep(0.1)
        self.fail("the running simulation wrote no frames")

    def test_concurrent_runs_on_one_output(self):
        out = self.path("run.h5")
        a = self.start(out, ["run.steps=10000000", "output.snapshot_every=200", "output.checkpoint_every=0"])
        n0 = self.wait_frames(out, 2)
        for extra in ([], ["--force"], ["--resume"]):
            with self.subTest(args=extra):
                p = sim(["-o", out] + extra, SHORT, check=False)
                line = error_line(self, p)
                self.assertIn("is being written by another granvdw-sim (pid %d)" % a.pid, line)
        self.assertIsNone(a.poll(), "the running simulation stopped")
        # It goes on writing into the same file, which was never truncated.
        self.wait_frames(out, n0 + 2)
        a.send_signal(signal.SIGTERM)
        _, err = a.communicate(timeout=60)
        self.assertEqual(a.returncode, 128 + signal.SIGTERM, err)
        with h5py.File(out, "r") as f:
            steps = f["particles/all/position/step"][()]
        self.assertGreaterEqual(len(steps), n0 + 2)
        np.testing.assert_array_equal(steps, np.arange(len(steps)) * 200)
        self.assertFalse(os.path.exists(out + ".lock"))

    def test_file_held_open_by_a_reader(self):
        out = self.path("run.h5")
        sim(["-o", out], SHORT)
        before = sha(out)
        os.environ["HDF5_USE_FILE_LOCKING"] = "TRUE"
        with h5py.File(out, "r"):
            line = error_line(self, sim(["-o", out, "--force"], SHORT, check=False))
            self.assertIn("is open in another program (HDF5 file lock); not overwritten", line)
            line = error_line(self, sim(["-o", out, "--resume"], LONGER, check=False))
            self.assertIn("HDF5_USE_FILE_LOCKING=FALSE", line)
        self.assertEqual(sha(out), before)
        no_temporaries(self, self.dir)

    def test_force_replaces_without_truncating(self):
        out = self.path("run.h5")
        sim(["-o", out], SHORT)
        with open(out, "rb") as held:  # a reader that takes no lock
            old = held.read()
            held.seek(0)
            sim(["-o", out, "--force"], SHORT + ["init.seed=3"])
            self.assertEqual(held.read(), old)
        self.assertNotEqual(sha(out), hashlib.sha256(old).hexdigest())
        no_temporaries(self, self.dir)


if __name__ == "__main__":
    unittest.main()
