"""The granvdw Python module against granvdw-analyze on the same trajectory:
per-particle arrays equal to the CSV of `particles` to the last bit (the CLI
prints the shortest decimal that reads back as the same double), classify()
equal to `classify --json`, and the CLI's errors as granvdw.Error."""
import contextlib
import io
import json
import os
import subprocess
import tempfile
import time
import unittest

import h5py
import numpy as np

import granvdw

SIM = os.environ["GRANVDW_SIM"]
ANALYZE = os.environ["GRANVDW_ANALYZE"]
SOURCE = os.environ["GRANVDW_SOURCE_DIR"]

# 12 d x 10 d x 10 d at phi = 0.16 (N = 367), started from a crystal so that
# the frames have solid-like particles, clusters and a dense mode.
RUN = ["box.lx=12", "box.ly=10", "box.lz=10", "system.filling_fraction=0.16",
       "init.mode=\"crystal\"", "run.steps=1000", "output.snapshot_every=500",
       "output.thermo_every=100", "output.checkpoint_every=1000"]

INTEGER = ("Z", "xi", "solid", "cluster")


def run(cmd):
    p = subprocess.run(cmd, capture_output=True, text=True)
    if p.returncode != 0:
        raise AssertionError(f"{' '.join(cmd)} exited {p.returncode}:\n{p.stderr}")
    return p


class ModuleTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls._tmp = tempfile.TemporaryDirectory()
        cls.dir = cls._tmp.name
        cls.h5 = os.path.join(cls.dir, "run.h5")
        cmd = [SIM, os.path.join(SOURCE, "data", "thesis.toml"), "--quiet", "-o", cls.h5]
        for o in RUN:
            cmd += ["--set", o]
        run(cmd)
        cls.traj = granvdw.open(cls.h5)

    @classmethod
    def tearDownClass(cls):
        cls._tmp.cleanup()

    def cli_particles(self, frame, *options):
        out = os.path.join(self.dir, f"particles{frame}.csv")
        run([ANALYZE, "particles", self.h5, "--frames", str(frame), "-q", "-o", out, *options])
        return np.genfromtxt(out, delimiter=",", names=True)

    def analysis(self, frame, **settings):
        t = self.traj
        fa = granvdw.FrameAnalysis(t.box(frame), t.diameter, **settings)
        return fa.compute(t[frame], box=t.box(frame))

    def assert_same_particles(self, csv, fa):
        np.testing.assert_array_equal(csv["x"], fa.positions[:, 0])
        np.testing.assert_array_equal(csv["y"], fa.positions[:, 1])
        np.testing.assert_array_equal(csv["z"], fa.positions[:, 2])
        for name in ("Z", "q4", "q6", "w4", "w6", "q4bar", "q6bar", "xi", "solid", "cluster", "volume",
                     "phi_loc"):
            with self.subTest(field=name):
                values = getattr(fa, name)
                self.assertEqual(values.dtype, np.int32 if name in INTEGER else np.float64)
                np.testing.assert_array_equal(csv[name], values)

    def test_particles_equal_the_cli_csv_bit_for_bit(self):
        for frame in (0, len(self.traj) - 1):
            with self.subTest(frame=frame):
                self.assert_same_particles(self.cli_particles(frame), self.analysis(frame))

    def test_settings_reach_the_analysis(self):
        csv = self.cli_particles(-1, "--rc", "1.2", "--dc", "0.7", "--xi-min", "4")
        fa = self.analysis(-1, rc=1.2, dc=0.7, xi_min=4)
        self.assert_same_particles(csv, fa)
        self.assertNotEqual(list(fa.Z), list(self.analysis(-1).Z))

    def test_diameter_option_as_in_the_cli(self):
        csv = self.cli_particles(-1, "--diameter", "80um")
        t = granvdw.open(self.h5, diameter="80um")
        self.assertAlmostEqual(t.diameter, 80e-6, delta=1e-18)  # 80 * 1e-6, as the CLI parses it
        self.assertEqual(granvdw.open(self.h5, diameter=80e-6).diameter, 80e-6)
        fa = granvdw.FrameAnalysis(t.box(-1), t.diameter).compute(t[-1])
        self.assert_same_particles(csv, fa)
        with self.assertRaisesRegex(granvdw.Error, "--diameter"):
            granvdw.open(self.h5, diameter="80 parsecs")

    def test_crystal_frame_has_solid_clusters(self):
        fa = self.analysis(0)
        self.assertGreater(fa.solid.sum(), 0)
        self.assertEqual(fa.cluster_sizes.sum(), (fa.cluster >= 0).sum())
        self.assertGreater(fa.Q6, 0.3)

    def test_frame_values_equal_the_observables_series(self):
        out = os.path.join(self.dir, "obs")
        run([ANALYZE, "observables", self.h5, "--frames", "-1", "-q", "-o", out + ".h5"])
        fa = self.analysis(-1)
        values = fa.frame_values
        with h5py.File(out + ".h5", "r") as f:
            for name, value in values.items():
                with self.subTest(name=name):
                    np.testing.assert_array_equal(f["frames"][name][()].ravel()[-1], value)
            r, g = fa.rdf
            np.testing.assert_array_equal(f["rdf/r"][()], r)
            np.testing.assert_array_equal(f["rdf/g"][()], g)
            np.testing.assert_array_equal(f["profiles/x/counts"][()], fa.profile_x["counts"])
        for name in ("Q4", "Q6", "W4", "W6"):
            self.assertEqual(values[name], getattr(fa, name))
        np.testing.assert_array_equal(fa.phi_pmax, values["phi_pmax"])
        self.assertEqual(fa.profile_x["counts"].sum(), self.traj.n_particles)

    def test_threads_do_not_change_results(self):
        one = self.analysis(-1)
        two = granvdw.FrameAnalysis(self.traj.box(-1), self.traj.diameter).compute(
            self.traj[-1], box=self.traj.box(-1), threads=2)
        for name in ("q6", "q6bar", "volume"):
            np.testing.assert_array_equal(getattr(one, name), getattr(two, name))
        before = granvdw.get_num_threads()
        one.compute(self.traj[-1], threads=1)
        self.assertEqual(granvdw.get_num_threads(), before)

    def test_trajectory_matches_the_file(self):
        t = self.traj
        with h5py.File(self.h5, "r") as f:
            pos = f["particles/all/position"]
            self.assertEqual(len(t), pos["value"].shape[0])
            np.testing.assert_array_equal(t.steps, pos["step"][()])
            np.testing.assert_array_equal(t.times, pos["time"][()])
            self.assertEqual(t.n_particles, pos["value"].shape[1])
        self.assertEqual(t[-1].shape, (t.n_particles, 3))
        np.testing.assert_array_equal(t[-1], t[len(t) - 1])
        self.assertEqual(len(list(t)), len(t))
        box = t.box(0)
        self.assertEqual(box.walls, t.walls(0))
        self.assertTrue((t[0][:, 0] >= 0).all() and (t[0][:, 0] <= box.lx).all())
        with self.assertRaises(IndexError):
            t[len(t)]

    def test_reprs_show_the_state(self):
        fa = granvdw.FrameAnalysis(self.traj.box(-1), self.traj.diameter)
        self.assertIn("no frame computed yet", repr(fa))
        fa.compute(self.traj[-1], box=self.traj.box(-1))
        self.assertIn(f"{self.traj.n_particles} particles analysed", repr(fa))
        self.assertIn("rc = 1.01 d", repr(fa))
        self.assertIn(f"{len(self.traj)} frames of {self.traj.n_particles} particles", repr(self.traj))

    def test_thread_counts_beyond_the_limit_are_refused(self):
        # Once a dead interpreter (threads=10**6).
        with self.assertRaisesRegex(granvdw.Error, "must be 1 to"):
            granvdw.set_num_threads(10**6)
        with self.assertRaisesRegex(granvdw.Error, "must be 1 to"):
            granvdw.classify(self.h5, threads=10**6)

    def test_notebook_conveniences(self):
        import pathlib
        import warnings
        t = self.traj
        # Slices as the CLI's --frames takes them: one (k, N, 3) array.
        every = t[::2]
        self.assertEqual(every.shape, (len(range(0, len(t), 2)), t.n_particles, 3))
        for k, i in enumerate(range(0, len(t), 2)):
            np.testing.assert_array_equal(every[k], t[i])
        self.assertEqual(t[-2:].shape[0], 2)
        # pathlib paths, and the reader's and classifier's warnings as Python warnings (a
        # notebook shows no stderr): this short run is not steady.
        self.assertEqual(granvdw.open(pathlib.Path(self.h5)).n_particles, t.n_particles)
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            report = granvdw.classify(pathlib.Path(self.h5), spacing=0, last=2)
        texts = [str(w.message) for w in caught]
        self.assertTrue(report["warnings"])
        self.assertEqual(texts, [f"{self.h5}: {w}" for w in report["warnings"]])
        self.assertTrue(all(w.category is UserWarning for w in caught))

    def test_classify_equals_the_cli_json(self):
        options = ["--spacing", "0", "--last", "2", "--threshold", "phi_dense=0.35"]
        cli = json.loads(run([ANALYZE, "classify", self.h5, "--json", *options]).stdout)
        py = granvdw.classify(self.h5, spacing=0, last=2, thresholds={"phi_dense": 0.35})
        self.assertEqual(json.dumps(cli, sort_keys=True), json.dumps(py, sort_keys=True))
        self.assertIn(py["label"], ("cluster", "RCP-G", "PC-G", "L-G", "homogeneous-gas",
                                    "homogeneous-liquid", "traveling-wave", "undecided"))
        self.assertIsInstance(py["margin"], float)
        self.assertIn("evidence", py)

    def test_errors_are_granvdw_errors_with_the_cli_message(self):
        self.assertTrue(issubclass(granvdw.Error, RuntimeError))
        missing = os.path.join(self.dir, "missing.h5")
        with self.assertRaises(granvdw.Error) as e:
            granvdw.open(missing)
        self.assertIn(missing, str(e.exception))
        p = subprocess.run([ANALYZE, "particles", missing, "-o", os.path.join(self.dir, "x.csv")],
                           capture_output=True, text=True)
        self.assertEqual(p.returncode, 1)
        self.assertIn(str(e.exception), p.stderr)
        with self.assertRaises(granvdw.Error) as e:
            granvdw.classify(missing)
        self.assertIn(missing, str(e.exception))
        with self.assertRaises(granvdw.Error):
            granvdw.classify(self.h5, thresholds={"no_such_threshold": 1.0})

    def test_docs_example_runs(self):
        with open(os.path.join(SOURCE, "docs", "python.md")) as f:
            text = f.read()
        code = text.split("```python\n", 1)[1].split("```", 1)[0]
        with contextlib.redirect_stdout(io.StringIO()) as out:
            exec(code.replace('"run.h5"', repr(self.h5)), {})
        self.assertIn("solid-like:", out.getvalue())

    def test_bad_input_is_refused(self):
        box = granvdw.Box(1.0, 1.0, walls=(0.0, 1.0))
        with self.assertRaisesRegex(granvdw.Error, r"\(N, 3\)"):
            granvdw.FrameAnalysis(box, 0.1).compute(np.zeros((4, 2)))
        with self.assertRaisesRegex(granvdw.Error, "particle 1 has a non-finite"):
            granvdw.FrameAnalysis(box, 0.1).compute(np.array([[0.1, 0.1, 0.5], [np.nan, 0, 0.5]]))
        with self.assertRaisesRegex(granvdw.Error, "compute"):
            granvdw.FrameAnalysis(box, 0.1).q6
        with self.assertRaises(granvdw.Error):
            granvdw.Box(1.0, 1.0, walls=(1.0, 0.0))
        with self.assertRaises(granvdw.Error):
            granvdw.FrameAnalysis(box, 0.1, rc=-1)


class DumpTrajectory(unittest.TestCase):
    """granvdw.open on a LAMMPS dump (the CLI test's fixture): frames in metres,
    sorted by id, the CLI's per-particle numbers."""
    DUMP = os.path.join(SOURCE, "tests", "analysis", "cli", "lammps", "custom.dump")

    def frames(self):
        with open(self.DUMP) as f:
            lines = f.read().splitlines()
        starts = [i for i, line in enumerate(lines) if line.startswith("ITEM: ATOMS")]
        n = int(lines[starts[0] - 5])
        out = []
        for s in starts:
            rows = np.array([[float(v) for v in line.split()] for line in lines[s + 1:s + 1 + n]])
            rows = rows[np.argsort(rows[:, 1])]  # columns z id radius x type y
            xyz = rows[:, [3, 5, 0]]
            edge = float(lines[s - 3].split()[1])  # x and y: [0, L)
            for a in (0, 1):  # LAMMPS wraps at reneighbouring only; Box::wrap
                w = np.fmod(xyz[:, a], edge)
                xyz[:, a] = np.where(w < 0, w + edge, w)
            out.append(xyz)
        return out

    def test_frames_in_metres_sorted_by_id(self):
        t = granvdw.open(self.DUMP)  # ITEM: UNITS si: already metres
        frames = self.frames()
        self.assertEqual(len(t), 3)
        np.testing.assert_array_equal(t.steps, [0, 300, 600])
        np.testing.assert_allclose(t.times, [0, 3e-6, 6e-6], rtol=1e-12)
        self.assertEqual(t.diameter, 2 * 3.5e-05)
        self.assertEqual(t.n_particles, 54)
        for k, want in enumerate(frames):
            np.testing.assert_array_equal(t[k], want)
        self.assertEqual(t.walls(0), (0.0, 2.4748749999999996e-04))
        um = granvdw.open(self.DUMP, length_unit="um")  # the numbers as micrometres
        np.testing.assert_array_equal(um[0], frames[0] * 1e-6)
        walled = granvdw.open(self.DUMP, walls=(-1e-5, 3e-4))
        self.assertEqual(walled.walls(2), (-1e-5, 3e-4))

    def test_same_numbers_as_the_cli(self):
        t = granvdw.open(self.DUMP)
        with tempfile.TemporaryDirectory() as d:
            out = os.path.join(d, "p.csv")
            run([ANALYZE, "particles", self.DUMP, "--frames", "-1", "-q", "-o", out])
            cli = np.genfromtxt(out, delimiter=",", names=True)
        a = granvdw.FrameAnalysis(t.box(-1), t.diameter).compute(t[-1])
        np.testing.assert_array_equal(a.q6, cli["q6"])
        np.testing.assert_array_equal(a.phi_loc, cli["phi_loc"])

    def test_errors_name_file_and_line(self):
        with tempfile.TemporaryDirectory() as d:
            bad = os.path.join(d, "bad.dump")
            with open(self.DUMP) as f, open(bad, "w") as g:
                g.write(f.read().replace("ITEM: ATOMS z id", "ITEM: ATOMS z num"))
            with self.assertRaisesRegex(granvdw.Error, "bad.dump: timestep 0, line 13: .* no 'id' column"):
                granvdw.open(bad)


class LiveTrajectory(unittest.TestCase):
    def test_opens_a_run_that_is_still_writing(self):
        # The simulator writes in HDF5 SWMR mode: no environment setting needed.
        with tempfile.TemporaryDirectory() as d:
            h5 = os.path.join(d, "run.h5")
            cmd = [SIM, os.path.join(SOURCE, "data", "thesis.toml"), "--quiet", "-o", h5]
            for o in RUN[:4] + ["run.steps=100000000", "output.snapshot_every=200",
                                "output.checkpoint_every=0"]:
                cmd += ["--set", o]
            proc = subprocess.Popen(cmd, stderr=subprocess.PIPE, text=True)
            try:
                deadline = time.time() + 60
                while True:
                    self.assertIsNone(proc.poll(), "the simulation ended")
                    if time.time() > deadline:
                        self.fail("the running simulation wrote no frames")
                    try:
                        with h5py.File(h5, "r", swmr=True) as f:
                            if f["particles/all/position/step"].shape[0] >= 2:
                                break
                    except (OSError, KeyError):
                        pass
                    time.sleep(0.05)
                traj = granvdw.open(h5)
                self.assertGreaterEqual(len(traj), 2)
                self.assertEqual(traj.n_particles, 367)
                self.assertTrue(np.all(np.isfinite(traj[-1])))
                self.assertIsNone(proc.poll(), "the simulation stopped while being read")
            finally:
                proc.kill()
                proc.communicate()


if __name__ == "__main__":
    unittest.main()
