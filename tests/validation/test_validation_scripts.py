"""The validation helpers behind docs/validation.md (data/validation/*.py).

frame_series.py's aggregate counting on a frame built by hand, where every
number is known; on a simulated frame (an fcc slab beside a gas) its gas
fraction against the classifier's, crystal_series.py's counts against the
lattice, and table.py's row against `granvdw-analyze classify`."""
import csv
import json
import os
import subprocess
import sys
import unittest

import numpy as np

SOURCE = os.environ["GRANVDW_SOURCE_DIR"]
ANALYZE = os.environ["GRANVDW_ANALYZE"]
SCRIPTS = os.path.join(SOURCE, "data", "validation")
sys.path.insert(0, SCRIPTS)
sys.path.insert(0, os.path.join(SOURCE, "tests", "cli"))
import frame_series  # noqa: E402
from simtest import TempDirTest, sim  # noqa: E402


def script(name, *args):
    cmd = [sys.executable, os.path.join(SCRIPTS, name)] + [str(a) for a in args]
    return subprocess.run(cmd, capture_output=True, text=True)


def read_csv(path):
    with open(path, newline="") as f:
        return [{k: float(v) for k, v in r.items()} for r in csv.DictReader(f)]


class FrameRow(TempDirTest):
    """A 4 x 4 x 4 simple cubic block at spacing d (bonds at d < 1.01 d) across
    the periodic x boundary, a pair, and five isolated particles."""

    D = 70e-6
    EDGES = np.array([20.0, 10.0, 10.0]) * D

    def frame(self):
        g = np.arange(4.0)
        block = np.array([(x - 1.5, y + 2, z + 3) for x in g for y in g for z in g])
        pair = np.array([[10.0, 5.0, 0.5], [11.0, 5.0, 0.5]])
        # Two singles face each other through the walls, 9 d apart in z:
        # z is not periodic, so they must stay apart.
        singles = np.array([[8.0, 1.0, 0.5], [8.0, 1.0, 9.5], [14.0, 8.0, 5.0], [17.0, 2.0, 2.0],
                            [6.0, 7.0, 7.5]])
        return np.vstack([block, pair, singles]) * self.D

    def test_counts_aggregates_coordination_and_extent(self):
        gas, largest, z_dense, extent = frame_series.frame_row(self.frame(), self.EDGES, self.D)
        n = 64 + 2 + 5
        self.assertAlmostEqual(gas, 7 / n, places=12)
        self.assertAlmostEqual(largest, 64 / n, places=12)
        # 3 x 4 x 4 bonds along each of 3 axes, two ends each.
        self.assertAlmostEqual(z_dense, 2 * 3 * 48 / 64, places=12)
        # The block wraps: x from -1.5 d to 1.5 d is 3 d, not 17 d.
        self.assertAlmostEqual(extent, 3.0, places=9)

    def test_picked_frames_keep_the_last(self):
        self.assertEqual(frame_series.picked_frames(list(range(10)), 4), [0, 4, 8, 9])
        self.assertEqual(frame_series.picked_frames(list(range(10)), 3), [0, 3, 6, 9])
        steps = [0, 100, 200, 300, 400]
        self.assertEqual(frame_series.picked_frames(steps, 2, after=100), [2, 4])
        self.assertEqual(frame_series.picked_frames(steps, 2, after=400), [])

    def test_append_refuses_a_foreign_csv(self):
        bad = self.path("bad.csv")
        with open(bad, "w") as f:
            f.write("step,gas\n0,0.5\n")
        with self.assertRaises(SystemExit) as e:
            frame_series.last_step(bad)
        self.assertIn("bad.csv", str(e.exception))


class SimulatedSlab(TempDirTest):
    """An fcc slab of 90 % of N = 917 (12 d x 10 d x 10 d, phi = 0.4) beside a
    gas, 1000 steps: the crystal starts at rest with its neighbours at d."""

    @classmethod
    def setUpClass(cls):
        import tempfile
        cls._dir = tempfile.TemporaryDirectory()
        cls.traj = os.path.join(cls._dir.name, "slab.h5")
        sim(["-o", cls.traj], ["system.filling_fraction=0.4", "init.mode=crystal", "init.lattice=fcc",
                               "init.crystal_fraction=0.9", "run.steps=1000"])

    @classmethod
    def tearDownClass(cls):
        cls._dir.cleanup()

    def classify(self):
        p = subprocess.run([ANALYZE, "classify", self.traj, "--json", "--last", "1", "--threads", "1"],
                           capture_output=True, text=True)
        self.assertEqual(p.returncode, 0, p.stderr)
        return json.loads(p.stdout)

    def test_gas_fraction_is_the_classifiers(self):
        out = self.path("series.csv")
        p = script("frame_series.py", self.traj, "--every", "1", "--csv", out)
        self.assertEqual(p.returncode, 0, p.stderr)
        rows = read_csv(out)
        self.assertEqual([r["step"] for r in rows], [0, 500, 1000])
        self.assertAlmostEqual(rows[-1]["gas_fraction"], self.classify()["evidence"]["gas_fraction"], places=4)
        # The gas is the 10 % not in the slab, give or take chance contacts.
        self.assertAlmostEqual(rows[0]["gas_fraction"], 0.1, delta=0.01)

    def test_crystal_counts_of_the_lattice(self):
        out = self.path("crystal.csv")
        p = script("crystal_series.py", self.traj, "--every", "2", "--csv", out, "--analyze", ANALYZE)
        self.assertEqual(p.returncode, 0, p.stderr)
        first = read_csv(out)[0]
        self.assertEqual(first["step"], 0)
        # Every slab particle is solid-like, and one connected solid cluster.
        self.assertAlmostEqual(first["solid_fraction"], round(0.9 * 917) / 917, delta=1e-3)
        self.assertAlmostEqual(first["largest_solid_cluster"], first["solid_fraction"], delta=1e-3)
        # The slab's surfaces face the gas with large Voronoi cells (phi_loc
        # < 0.3): solid-like, not dense, so the share of the dense part stays
        # a share.
        self.assertLess(first["dense_fraction"], first["solid_fraction"])
        self.assertGreater(first["solid_of_dense"], 0.95)
        self.assertLessEqual(first["solid_of_dense"], 1.0)
        # Ideal fcc fills pi / sqrt(18) = 0.7405: the 0.74-0.75 bin.
        self.assertAlmostEqual(first["phi_loc_mode"], 0.745, places=3)
        self.assertGreater(first["xi12_fraction"], 0.3)

    def test_table_row_is_the_classification(self):
        runs = self.path("runs.csv")
        with open(runs, "w") as f:
            f.write('name,series,thesis\nslab,"a test series",a slab\n')
        os.symlink(self.traj, self.path("slab.h5"))
        p = script("table.py", "--runs", runs, "--dir", self.dir, "--analyze", ANALYZE, "--last", "1")
        self.assertEqual(p.returncode, 0, p.stderr)
        rows = [line for line in p.stdout.splitlines() if line.startswith("| slab |")]
        self.assertEqual(len(rows), 1, p.stdout)
        cells = [c.strip() for c in rows[0].strip("|").split("|")]
        c = self.classify()
        self.assertEqual(cells[1:8], ["12 x 10", "0.46", "0.20", "crystal", "1", "1e+03", "0.001"])
        self.assertTrue(cells[8].startswith(c["label"] + " ("), cells[8])
        self.assertEqual(cells[9], f"{c['evidence']['gas_fraction']:.3f}")
        self.assertEqual(cells[-1], "a slab")

    def test_table_names_an_unknown_run(self):
        runs = self.path("runs.csv")
        with open(runs, "w") as f:
            f.write("name,series,thesis\nslab,s,t\n")
        p = script("table.py", "--runs", runs, "--dir", self.dir, "--analyze", ANALYZE, "--only", "nosuch")
        self.assertNotEqual(p.returncode, 0)
        self.assertIn("nosuch", p.stderr)


if __name__ == "__main__":
    unittest.main()
