"""End-to-end tests of granvdw-analyze (run by CTest with Debian's python3,
h5py and numpy): a plain H5MD file written here with h5py, as another program
would, and small trajectories of granvdw-sim, intact, killed and broken. The
executables come in GRANVDW_ANALYZE and GRANVDW_SIM."""
import json
import os
import shutil
import subprocess
import sys
import tempfile
import unittest

import h5py
import numpy as np

sys.path.insert(0, os.path.join(os.environ["GRANVDW_SOURCE_DIR"], "tests", "cli"))
from simtest import TempDirTest, sim  # noqa: E402  (sim: the small thesis box, N = 367, 5 frames)

ANALYZE = os.environ["GRANVDW_ANALYZE"]
D = 70e-6
COLUMNS = "frame,id,x,y,z,Z,q4,q6,w4,w6,q4bar,q6bar,xi,solid,cluster,volume,phi_loc".split(",")


def analyze(args, check=True):
    p = subprocess.run([ANALYZE] + [str(a) for a in args], capture_output=True, text=True)
    if check and p.returncode != 0:
        raise AssertionError(f"granvdw-analyze {' '.join(map(str, args))} exited {p.returncode}:\n{p.stderr}")
    return p


def read_csv(path):
    return np.genfromtxt(path, delimiter=",", names=True)


def fcc_block(cells, d):
    """fcc with nearest-neighbour distance d, cells[0..2] cubic cells of edge d sqrt 2."""
    a = d * np.sqrt(2)
    basis = np.array([[0, 0, 0], [0.5, 0.5, 0], [0.5, 0, 0.5], [0, 0.5, 0.5]])
    grid = np.stack(np.meshgrid(*[np.arange(c) for c in cells], indexing="ij"), -1).reshape(-1, 1, 3)
    return ((grid + basis).reshape(-1, 3) * a), np.array(cells) * a


def write_plain_h5md(path, pos, edges, unit, scale):
    """H5MD 1.1 as any writer may do it: no /parameters, no walls, one frame."""
    with h5py.File(path, "w") as f:
        f.create_group("h5md").attrs["version"] = np.array([1, 1], dtype="i4")
        box = f.create_group("particles/all/box")
        box.attrs["dimension"] = 3
        box.attrs["boundary"] = np.array([b"periodic", b"periodic", b"none"], dtype="S8")
        box.create_dataset("edges", data=edges * scale).attrs["unit"] = np.bytes_(unit)
        g = f.create_group("particles/all/position")
        g.create_dataset("step", data=np.array([42], dtype="i8"))
        g.create_dataset("time", data=np.array([0.5]))
        g.create_dataset("value", data=(pos * scale)[None]).attrs["unit"] = np.bytes_(unit)


class PlainH5md(TempDirTest):
    """An fcc block in micrometres between the box faces z = 0 and Lz."""

    def setUp(self):
        super().setUp()
        pos, span = fcc_block((4, 4, 4), D)
        pos[:, 2] += D  # the box faces lie one d beyond the outer layers
        self.edges = np.array([span[0], span[1], pos[:, 2].max() + D])
        self.pos = pos
        self.src = self.path("fcc.h5")
        write_plain_h5md(self.src, pos, self.edges, "um", 1e6)

    def test_needs_the_diameter(self):
        p = analyze(["particles", self.src, "-o", self.path("p.csv")], check=False)
        self.assertNotEqual(p.returncode, 0)
        self.assertIn(self.src, p.stderr)
        self.assertIn("--diameter", p.stderr)

    def test_a_wrong_shape_is_named(self):
        with h5py.File(self.src, "r+") as f:
            del f["particles/all/position/value"]
            f["particles/all/position/value"] = self.pos[None, :, :2]
        p = analyze(["particles", self.src, "--diameter", "70um", "-o", self.path("p.csv")], check=False)
        self.assertNotEqual(p.returncode, 0)
        self.assertIn(self.src, p.stderr)
        self.assertIn("/particles/all/position/value must have shape [frames, N, 3]", p.stderr)

    def test_fcc_bulk_has_the_reference_values(self):
        out = self.path("p.csv")
        analyze(["particles", self.src, "--diameter", "70um", "-o", out, "--quiet"])
        with open(out) as f:
            self.assertEqual(f.readline().strip().split(","), COLUMNS)
        t = read_csv(out)
        self.assertEqual(len(t), len(self.pos))
        np.testing.assert_allclose(np.c_[t["x"], t["y"], t["z"]], self.pos, rtol=1e-12, atol=1e-18)
        z = t["z"]
        bulk = (z > z.min() + D) & (z < z.max() - D)  # the 4 inner (001) layers
        self.assertEqual(bulk.sum(), len(self.pos) // 2)
        np.testing.assert_array_equal(t["Z"][bulk], 12)
        np.testing.assert_allclose(t["q4"][bulk], 0.19094, atol=1e-4)
        np.testing.assert_allclose(t["q6"][bulk], 0.57452, atol=1e-4)
        np.testing.assert_allclose(t["w4"][bulk], -0.15932, atol=1e-4)
        np.testing.assert_allclose(t["w6"][bulk], -0.01316, atol=1e-4)
        np.testing.assert_allclose(t["q6bar"][bulk], 0.57452, atol=1e-4)
        np.testing.assert_array_equal(t["xi"][bulk], 12)
        np.testing.assert_allclose(t["phi_loc"][bulk], np.pi / (3 * np.sqrt(2)), rtol=1e-9)  # 0.7405
        np.testing.assert_array_equal(t["frame"], 0)
        np.testing.assert_array_equal(t["id"], np.arange(len(self.pos)))
        # The box faces act as walls: the cells fill the box.
        self.assertAlmostEqual(t["volume"].sum() / np.prod(self.edges), 1, delta=1e-9)

    def test_xyz_export_for_ovito(self):
        out = self.path("fcc.xyz")
        analyze(["xyz", self.src, "--diameter", "7e-5", "-o", out, "-q"])
        with open(out) as f:
            lines = f.read().splitlines()
        self.assertEqual(int(lines[0]), len(self.pos))
        self.assertEqual(len(lines), len(self.pos) + 2)
        head = lines[1]
        lattice = head.split('Lattice="')[1].split('"')[0].split()
        np.testing.assert_allclose(np.array(lattice, float).reshape(3, 3), np.diag(self.edges), rtol=1e-12)
        self.assertIn('pbc="T T F"', head)
        self.assertIn("step=42", head)
        props = head.split("Properties=")[1].split()[0].split(":")
        names = props[0::3]
        widths = [int(w) for w in props[2::3]]
        self.assertEqual(names, ["species", "pos", "id", "coordination"] + COLUMNS[6:] + ["radius"])
        self.assertEqual(props[1::3][names.index("q6")], "R")
        self.assertEqual(props[1::3][names.index("cluster")], "I")
        row = lines[2].split()
        self.assertEqual(len(row), sum(widths))
        self.assertEqual(row[0], "X")
        self.assertAlmostEqual(float(row[-1]), D / 2, delta=1e-18)

    def test_observables_of_the_crystal(self):
        out = self.path("obs.h5")
        p = analyze(["observables", self.src, "--diameter", "70um", "-o", out, "--json", "-q"])
        summary = json.loads(p.stdout)
        self.assertEqual(summary["frames"], [0])
        self.assertEqual(summary["n_particles"], len(self.pos))
        self.assertAlmostEqual(summary["phi_pmax"], 0.7405, delta=0.005)
        with h5py.File(out, "r") as f:
            self.assertEqual(f["frames/step"][()].tolist(), [42])
            self.assertEqual(f["frames/Q6"].attrs["unit"], b"1")
            self.assertLess(abs(f["frames/voronoi_residual"][0]), 1e-12)
            self.assertEqual(f["frames/cluster_count"][0], 1)


class SimulatedRun(TempDirTest):
    """A 367-particle run of granvdw-sim, 5 frames with moving walls."""

    @classmethod
    def setUpClass(cls):
        cls._run = tempfile.TemporaryDirectory()
        cls.trajectory = os.path.join(cls._run.name, "run.h5")
        sim(["-o", cls.trajectory], ["drive.amplitude=0.46"])

    @classmethod
    def tearDownClass(cls):
        cls._run.cleanup()

    def copy(self):
        dst = self.path("copy.h5")
        shutil.copy(self.trajectory, dst)
        return dst

    def test_particles_csv_columns_and_volume_sums(self):
        out = self.path("p.csv")
        analyze(["particles", self.trajectory, "--frames", ":", "-o", out])
        with open(out) as f:
            self.assertEqual(f.readline().strip().split(","), COLUMNS)
        t = read_csv(out)
        with h5py.File(self.trajectory, "r") as f:
            pos = f["particles/all/position/value"][()].astype(float)
            walls = f["observables/wall_position/value"][()]
            wall_steps = f["observables/wall_position/step"][()]
            steps = f["particles/all/position/step"][()]
            lx, ly, _ = f["particles/all/box/edges"][()]
        n = pos.shape[1]
        self.assertEqual(len(t), 5 * n)
        for k in range(5):
            rows = t[t["frame"] == k]
            np.testing.assert_array_equal(rows["id"], np.arange(n))
            zlo, zhi = walls[np.searchsorted(wall_steps, steps[k])]
            # Cells periodic in x, y and clipped by the walls fill the slab.
            self.assertAlmostEqual(rows["volume"].sum() / (lx * ly * (zhi - zlo)), 1, delta=1e-9)
            np.testing.assert_allclose(rows["phi_loc"], np.pi / 6 * D**3 / rows["volume"], rtol=1e-12)
            # Z against a brute-force count within 1.01 d (minimum image in x, y).
            r = pos[k]
            dr = r[None, :, :] - r[:, None, :]
            dr[..., 0] -= lx * np.round(dr[..., 0] / lx)
            dr[..., 1] -= ly * np.round(dr[..., 1] / ly)
            dist = np.sqrt((dr**2).sum(-1))
            np.testing.assert_array_equal(rows["Z"], (dist < 1.01 * D).sum(1) - 1)
            np.testing.assert_array_equal(rows["cluster"] >= 0, rows["solid"] == 1)
            np.testing.assert_array_equal(rows["solid"], rows["xi"] >= 6)
            np.testing.assert_array_equal(rows["q6"][rows["Z"] == 0], 0)

    def test_from_and_until_bound_the_pooled_frames(self):
        with h5py.File(self.trajectory, "r") as f:
            steps = f["particles/all/position/step"][()]
            times = f["particles/all/position/time"][()]
        common = ["--json", "--spacing", "0", "--last", "20"]
        j = json.loads(analyze(["classify", self.trajectory, "--from", steps[1], "--until", steps[3]] + common).stdout)
        self.assertEqual(j["frame_steps"], [int(s) for s in steps[1:4]])
        # The same bounds as times, in seconds.
        j = json.loads(analyze(["classify", self.trajectory, "--from", f"{times[2]:.9g}s",
                                "--until", f"{times[4]:.9g}s"] + common).stdout)
        self.assertEqual(j["frame_steps"], [int(s) for s in steps[2:5]])
        p = analyze(["classify", self.trajectory, "--from", f"{times[-1] * 2}s"], check=False)
        self.assertEqual(p.returncode, 1)
        self.assertIn("no frame between the start and the end", p.stderr)
        p = analyze(["classify", self.trajectory, "--until", "ten"], check=False)
        self.assertNotEqual(p.returncode, 0)
        self.assertIn("a time in seconds", p.stderr)

    def test_label_series_rows_are_the_labels_of_their_windows(self):
        with h5py.File(self.trajectory, "r") as f:
            times = f["particles/all/position/time"][()]
        window = (times[-1] - times[0]) / 2
        out = self.path("series.csv")
        analyze(["classify", self.trajectory, "--series", window, "--spacing", "0", "-o", out])
        with open(out) as f:
            header = f.readline().strip().split(",")
            rows = [dict(zip(header, line.strip().split(","))) for line in f]
        self.assertEqual(header[:8], ["t_start_s", "t_end_s", "first_step", "last_step", "frames", "label",
                                      "margin", "nearest"])
        self.assertEqual(len(rows), 2)  # windows of half the run, ending on its last frame
        self.assertAlmostEqual(float(rows[-1]["t_end_s"]), times[-1], delta=1e-9)
        self.assertAlmostEqual(float(rows[0]["t_start_s"]), times[0], delta=1e-9)
        # Every frame in one window: the first frame opens the first, the last closes the last.
        with h5py.File(self.trajectory, "r") as f:
            steps = [int(s) for s in f["particles/all/position/step"][()]]
        self.assertEqual(int(rows[0]["first_step"]), steps[0])
        self.assertEqual(int(rows[-1]["last_step"]), steps[-1])
        self.assertEqual(sum(int(r["frames"]) for r in rows), len(steps))
        for r in rows:
            j = json.loads(analyze(["classify", self.trajectory, "--json", "--spacing", "0",
                                    "--from", r["first_step"], "--until", r["last_step"]]).stdout)
            self.assertEqual(j["label"], r["label"])
            self.assertAlmostEqual(j["margin"], float(r["margin"]), delta=1e-4)
            self.assertAlmostEqual(j["evidence"]["largest_aggregate"], float(r["largest_aggregate"]), delta=1e-4)

    @unittest.skipUnless(os.path.exists("/dev/full"), "needs /dev/full")
    def test_a_report_lost_on_stdout_is_an_error(self):
        with open("/dev/full", "w") as full:
            p = subprocess.run([ANALYZE, "classify", self.trajectory, "--json"], stdout=full,
                               stderr=subprocess.PIPE, text=True)
        self.assertEqual(p.returncode, 1)
        self.assertIn("standard output", p.stderr)
        self.assertIn("No space left on device", p.stderr)

    def test_a_commands_outputs_appear_together_or_not_at_all(self):
        import hashlib
        out = self.path("o.h5")
        analyze(["observables", self.trajectory, "--frames", "-1", "-o", out, "-q"])
        with open(out, "rb") as f:
            before = hashlib.sha256(f.read()).hexdigest()
        blocker = self.path("notadir")
        with open(blocker, "w") as f:
            f.write("a file where the CSV directory should be\n")
        # The second output fails: the first, already written, is not replaced.
        p = analyze(["observables", self.trajectory, "--frames", ":", "-o", out, "--csv", blocker, "-q"],
                    check=False)
        self.assertEqual(p.returncode, 1, p.stderr)
        with open(out, "rb") as f:
            self.assertEqual(hashlib.sha256(f.read()).hexdigest(), before)
        self.assertEqual([f for f in os.listdir(self.dir) if ".tmp-" in f], [])
        # Two outputs given one path: refused, not "the later wins".
        t = self.path("t.csv")
        p = analyze(["table", self.trajectory, "-o", t, "--boundary", os.path.join(self.dir, ".", "t.csv")],
                    check=False)
        self.assertEqual(p.returncode, 1, p.stderr)
        self.assertIn("is also another output of this command", p.stderr)
        self.assertFalse(os.path.exists(t))

    def test_an_interrupted_command_leaves_no_temporary(self):
        import signal
        import time
        big = os.path.join(os.environ["GRANVDW_SOURCE_DIR"], "tests", "analysis", "phase", "corpus",
                           "sim-L160-A0.35-h0.20-dt2.h5")  # 18090 particles: the analysis takes a while
        out = self.path("particles.csv")
        p = subprocess.Popen([ANALYZE, "particles", big, "--frames", ":", "-o", out, "-q", "--threads", "1"],
                             stderr=subprocess.PIPE, text=True)
        deadline = time.time() + 60
        while time.time() < deadline and p.poll() is None and not [f for f in os.listdir(self.dir) if ".tmp-" in f]:
            time.sleep(0.005)
        p.send_signal(signal.SIGINT)
        p.wait(timeout=60)
        if p.returncode == 0:  # a machine fast enough to finish first: nothing was interrupted
            self.skipTest("the analysis finished before the signal")
        self.assertEqual(p.returncode, -signal.SIGINT, p.stderr.read())
        self.assertEqual([f for f in os.listdir(self.dir) if ".tmp-" in f], [])
        self.assertFalse(os.path.exists(out))

    def test_the_model_travels_with_the_file(self):
        j = json.loads(analyze(["classify", self.trajectory, "--json"]).stdout)["parameters"]
        with h5py.File(self.trajectory, "r") as f:
            derived = dict(f["parameters/derived"].attrs)
        self.assertEqual(derived["damping_mass"].decode() if isinstance(derived["damping_mass"], bytes)
                         else derived["damping_mass"], "reduced")
        self.assertEqual(j["damping_mass"], "reduced")
        self.assertEqual(j["h0"], 2e-10)
        self.assertEqual(j["shift_c"], 100)
        # U0 = H d/(12 h0) - H/6 (docs/model.md), in the file and in the report.
        u0 = 8e-20 * D / (12 * 2e-10) - 8e-20 / 6
        self.assertAlmostEqual(derived["U0"] / u0, 1, delta=1e-12)
        self.assertAlmostEqual(j["U0"] / u0, 1, delta=1e-12)
        self.assertEqual(j["eps_pair"], 0.9)
        self.assertAlmostEqual(derived["restitution_wall"], j["eps_wall"], delta=1e-12)
        self.assertAlmostEqual(j["eps_wall"], 0.928, delta=1e-3)
        table = self.path("t.csv")
        analyze(["table", self.trajectory, "-o", table])
        with open(table) as f:
            row = dict(zip(f.readline().strip().split(","), f.readline().strip().split(",")))
        self.assertEqual(row["damping_mass"], "reduced")
        self.assertAlmostEqual(float(row["U0"]) / u0, 1, delta=1e-9)
        self.assertEqual(float(row["h0"]), 2e-10)

    def test_results_do_not_depend_on_the_thread_count(self):
        one, two = self.path("1.csv"), self.path("2.csv")
        analyze(["particles", self.trajectory, "--frames", "::2", "-o", one, "--threads", "1"])
        analyze(["particles", self.trajectory, "--frames", "::2", "-o", two, "--threads", "2"])
        with open(one) as a, open(two) as b:
            self.assertEqual(a.read(), b.read())

    def test_observables_hdf5_csv_and_json(self):
        out, csv = self.path("obs.h5"), self.path("tables")
        p = analyze(["observables", self.trajectory, "--frames", "-3:", "-o", out, "--csv", csv, "--json"])
        summary = json.loads(p.stdout)
        self.assertEqual(summary["frames"], [2, 3, 4])
        self.assertEqual(summary["step_range"], [1000, 2000])
        with h5py.File(out, "r") as f, h5py.File(self.trajectory, "r") as run:
            n = run["particles/all/position/value"].shape[1]
            self.assertEqual(f.attrs["n_particles"], n)
            self.assertEqual(f["frames/frame"][()].tolist(), [2, 3, 4])
            walls = run["observables/wall_position/value"][()]
            np.testing.assert_allclose(f["frames/wall_bottom"][()], walls[2:, 0])
            self.assertTrue(np.all(np.abs(f["frames/voronoi_residual"][()]) < 1e-12))
            for name in ("phi_loc", "q6", "Z", "xi"):
                g = f["distributions/" + name]
                self.assertEqual(g["counts"].shape[0], 3)
                per_frame = g["counts"][()].sum(1) + g["underflow"][()] + g["overflow"][()]
                np.testing.assert_array_equal(per_frame, n)
                np.testing.assert_array_equal(g["total"][()], g["counts"][()].sum(0))
                self.assertAlmostEqual((g["density"][()] * np.diff(g["edges"][()])).sum(), 1, delta=1e-12)
            self.assertEqual(f["rdf/r"].attrs["unit"], b"m")
            np.testing.assert_allclose(f["profiles/x/filling_fraction"][()].mean(),
                                       f["frames/phi"][()].mean(), rtol=1e-9)
            self.assertEqual(f["thermo/kinetic_energy/step"][()].tolist(), list(range(1000, 2001, 100)))
            self.assertEqual(f["thermo/kinetic_energy/value"].attrs["unit"], b"J")
        frames = read_csv(os.path.join(csv, "frames.csv"))
        self.assertEqual(frames["step"].tolist(), [1000, 1500, 2000])
        self.assertAlmostEqual(summary["mean"]["Q6"], frames["Q6"].mean(), delta=1e-12)
        for name in ("rdf", "profile_x", "profile_z", "modes_x", "distribution_phi_loc",
                     "distribution_q6_frames"):
            self.assertTrue(os.path.getsize(os.path.join(csv, name + ".csv")) > 0, name)

    def test_killed_run_skips_the_truncated_frame(self):
        for damage in ("nan", "short"):
            src = self.copy()
            with h5py.File(src, "r+") as f:
                value = f["particles/all/position/value"]
                if damage == "nan":  # the last frame extended but never written
                    value[4] = np.nan
                else:  # positions one frame shorter than their step and time
                    value.resize(4, axis=0)
            out = self.path("obs.h5")
            p = analyze(["observables", src, "--frames", ":", "-o", out, "--json", "-q"])
            self.assertIn("warning", p.stderr, damage)
            self.assertIn(src, p.stderr)
            self.assertEqual(json.loads(p.stdout)["frames"], [0, 1, 2, 3], damage)

    def test_errors_name_file_dataset_and_frame(self):
        src = self.copy()
        with h5py.File(src, "r+") as f:
            z = f["observables/wall_position/value"][2, 1]
            f["particles/all/position/value"][2, 7, 2] = z + 2 * D
        p = analyze(["particles", src, "--frames", "1:3", "-o", self.path("p.csv")], check=False)
        self.assertNotEqual(p.returncode, 0)
        for part in (src, "/particles/all/position", "frame 2", "particle 7", "outside the walls"):
            self.assertIn(part, p.stderr)

        with h5py.File(src, "r+") as f:
            f["particles/all/position/value"][1, 3, 0] = np.nan
        p = analyze(["observables", src, "--frames", ":2", "-o", self.path("o.h5")], check=False)
        self.assertNotEqual(p.returncode, 0)
        for part in (src, "frame 1", "particle 3", "non-finite"):
            self.assertIn(part, p.stderr)

        with h5py.File(src, "r+") as f:
            del f["particles/all/box"]
        p = analyze(["xyz", src, "-o", self.path("x.xyz")], check=False)
        self.assertNotEqual(p.returncode, 0)
        self.assertIn(src, p.stderr)
        self.assertIn("particles/all/box", p.stderr)

        p = analyze(["particles", self.trajectory, "--frames", "7:", "-o", self.path("p.csv")], check=False)
        self.assertNotEqual(p.returncode, 0)
        self.assertIn("--frames 7:", p.stderr)
        self.assertIn("selects no frames", p.stderr)


if __name__ == "__main__":
    unittest.main()
