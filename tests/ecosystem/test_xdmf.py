"""The XDMF files for ParaView (docs/analysis.md, "ParaView"): the one the
simulator writes beside every trajectory and `granvdw-analyze xdmf`, with
and without --particles. Their structure is checked here with h5py and the
XML parser; ParaView itself (pvpython under xvfb-run) opens them when it is
installed (WITH_PARAVIEW=1 scripts/install-deps), else those tests skip."""
import json
import os
import shutil
import subprocess
import sys
import unittest
import xml.etree.ElementTree as ET

import h5py
import numpy as np

SOURCE = os.environ["GRANVDW_SOURCE_DIR"]
sys.path.insert(0, os.path.join(SOURCE, "tests", "cli"))
from simtest import TempDirTest, sim  # noqa: E402  (N = 367, 5 frames)

ANALYZE = os.environ["GRANVDW_ANALYZE"]
PV_CHECK = os.path.join(os.path.dirname(os.path.abspath(__file__)), "pv_check.py")
HAVE_PARAVIEW = shutil.which("pvpython") and shutil.which("xvfb-run")
FIELDS = ["coordination", "q4", "q6", "w4", "w6", "q4bar", "q6bar", "xi", "solid", "cluster", "volume", "phi_loc"]


def analyze(args):
    p = subprocess.run([ANALYZE] + list(args), capture_output=True, text=True)
    if p.returncode != 0:
        raise AssertionError(f"granvdw-analyze {' '.join(args)} exited {p.returncode}:\n{p.stderr}")
    return p


def heavy(item, base):
    """(file, dataset, slab start or None) of an HDF DataItem."""
    ref, _, slab = item.text.strip().partition("|")
    file, dataset = ref.split(":", 1)
    start = int(slab.split(":")[0].split()[0]) if slab else None
    return os.path.join(base, file), dataset, start


def paraview(*checks):
    """One pvpython run over (xdmf, reader, colour, png) checks; their reports."""
    args = [str(a) for check in checks for a in check]
    # 24-bit screen: xvfb-run's default 8-bit one leaves the pictures blank. xvfb-run -a
    # can hand out a display whose server is not up yet ("bad X server connection"): retry.
    for _ in range(3):
        p = subprocess.run(["xvfb-run", "-a", "-s", "-screen 0 1024x768x24", "pvpython", PV_CHECK] + args,
                           capture_output=True, text=True, timeout=180)
        if "bad X server connection" not in p.stdout + p.stderr:
            break
    if p.returncode != 0:
        raise AssertionError(f"pvpython exited {p.returncode}:\n{p.stdout[-3000:]}\n{p.stderr[-3000:]}")
    return json.loads(p.stdout.strip().splitlines()[-1])


def assert_not_blank(test, png):
    import matplotlib.image
    img = matplotlib.image.imread(png)[..., :3]
    colours = np.unique(img.reshape(-1, 3), axis=0)
    test.assertGreater(len(colours), 10, png + " is (nearly) one colour")
    # The 367 particles cover about 2 % of the picture, the 8 wall corners 0.05 %.
    background = np.all(img == img[0, 0], axis=-1)
    test.assertGreater((~background).mean(), 0.01, png + ": hardly anything drawn")


class Trajectory(TempDirTest):
    """A small run of the simulator with its XDMF."""

    def setUp(self):
        super().setUp()
        self.run_h5 = self.path("run.h5")
        sim(["-o", self.run_h5], ["drive.amplitude=0.46"])
        with h5py.File(self.run_h5, "r") as f:
            self.pos = f["particles/all/position/value"][()]
            self.vel = f["particles/all/velocity/value"][()]
            self.times = f["particles/all/position/time"][()]
            walls = f["observables/wall_position"]
            rows = np.searchsorted(walls["step"][()], f["particles/all/position/step"][()])
            self.walls = walls["value"][()][rows]

    def particle_grids(self, path):
        root = ET.parse(path).getroot()
        collections = root.find("Domain").findall("Grid")
        self.assertEqual([g.get("Name") for g in collections], ["particles", "walls"])
        for c in collections:
            self.assertEqual(c.get("CollectionType"), "Temporal")
        return collections[0].findall("Grid"), collections[1].findall("Grid")


class XdmfFiles(Trajectory):
    def test_simulator_writes_xdmf_beside_the_trajectory(self):
        path = self.path("run.xdmf")
        self.assertTrue(os.path.exists(path))
        grids, walls = self.particle_grids(path)
        self.assertEqual(len(grids), len(self.times))
        self.assertEqual(len(walls), len(self.times))
        n = self.pos.shape[1]
        for k, g in enumerate(grids):
            self.assertAlmostEqual(float(g.find("Time").get("Value")), self.times[k], delta=1e-15)
            topo = g.find("Topology")
            self.assertEqual((topo.get("TopologyType"), int(topo.get("NumberOfElements"))), ("Polyvertex", n))
            file, dataset, start = heavy(g.find("Geometry/DataItem"), self.dir)
            self.assertEqual((os.path.realpath(file), dataset, start),
                             (os.path.realpath(self.run_h5), "/particles/all/position/value", k))
            self.assertEqual(g.find("Geometry/DataItem").get("Dimensions"), f"{n} 3")
            attrs = {a.get("Name"): a for a in g.findall("Attribute")}
            self.assertEqual(heavy(attrs["velocity"].find("DataItem"), self.dir)[1:],
                             ("/particles/all/velocity/value", k))
            for name, value in (("zlo", self.walls[k, 0]), ("zhi", self.walls[k, 1])):
                self.assertEqual(attrs[name].get("Center"), "Grid")
                self.assertAlmostEqual(float(attrs[name].find("DataItem").text), value, delta=1e-15)
            z = np.array(walls[k].find("Geometry/DataItem").text.split(), float).reshape(8, 3)[:, 2]
            np.testing.assert_allclose(z, np.repeat(self.walls[k], 4), atol=1e-15)

    def test_no_frames_no_xdmf_and_no_warning(self):
        out = self.path("noframes.h5")
        p = sim(["-o", out], ["output.snapshot_every=0"])
        self.assertFalse(os.path.exists(self.path("noframes.xdmf")))
        self.assertNotIn("warning", p.stderr)

    def test_vertex_cells_point_at_the_ids_once(self):
        # The particle numbers are /particles/all/id (0 .. N-1), not N numbers in every frame.
        with h5py.File(self.run_h5, "r") as f:
            np.testing.assert_array_equal(f["particles/all/id"][()], np.arange(self.pos.shape[1]))
        grids, _ = self.particle_grids(self.path("run.xdmf"))
        for g in grids:
            item = g.find("Topology/DataItem")
            self.assertEqual(item.get("Format"), "HDF")
            self.assertEqual(heavy(item, self.dir)[1:], ("/particles/all/id", None))
        n = str(self.pos.shape[1])
        root = ET.parse(self.path("run.xdmf")).getroot()
        inline = [i for i in root.iter("DataItem") if i.get("Format") == "XML" and i.get("Dimensions") == n]
        self.assertEqual(inline, [])

    def test_xdmf_never_replaces_the_data_it_describes(self):
        import hashlib

        def digest(path):
            with open(path, "rb") as f:
                return hashlib.sha256(f.read()).hexdigest()

        before = digest(self.run_h5)
        for target in (self.run_h5, os.path.join(self.dir, ".", "run.h5")):
            p = subprocess.run([ANALYZE, "xdmf", self.run_h5, "-o", target, "-q"], capture_output=True, text=True)
            self.assertEqual(p.returncode, 1, p.stderr)
            self.assertIn("refusing to overwrite", p.stderr)
            self.assertEqual(digest(self.run_h5), before)
        # No temporary left behind by the refusals or by a write.
        analyze(["xdmf", self.run_h5, "-o", self.path("ok.xdmf"), "-q"])
        self.assertEqual([f for f in os.listdir(self.dir) if ".tmp" in f], [])

    def test_the_simulator_keeps_a_trajectory_named_like_its_xdmf(self):
        for name, xdmf in (("traj.xdmf", "traj.xdmf.xdmf"), ("a.h5md", "a.h5md.xdmf"), ("a.h5", "a.xdmf")):
            out = self.path(name)
            sim(["-o", out], ["drive.amplitude=0.46"])
            with h5py.File(out, "r") as f:  # still the trajectory, not XML
                self.assertEqual(f["particles/all/position/value"].shape[0], len(self.times))
            self.assertTrue(os.path.exists(self.path(xdmf)), xdmf)
            ET.parse(self.path(xdmf))

    def test_analyze_writes_xdmf_for_any_frames(self):
        out = self.path("sel.xdmf")
        analyze(["xdmf", self.run_h5, "--frames", "1::2", "-o", out, "-q"])
        grids, _ = self.particle_grids(out)
        self.assertEqual([heavy(g.find("Geometry/DataItem"), self.dir)[2] for g in grids], [1, 3])
        analyze(["xdmf", self.run_h5, "--xdmf2", "-o", self.path("v2.xdmf"), "-q"])
        root = ET.parse(self.path("v2.xdmf")).getroot()
        self.assertEqual(root.get("Version"), "2.0")
        slab = root.find("Domain/Grid/Grid/Geometry/DataItem")
        self.assertEqual(slab.get("ItemType"), "HyperSlab")

    def test_particle_fields_file(self):
        parts = self.path("fields.h5")
        analyze(["xdmf", self.run_h5, "--particles", parts, "--frames", "-2:", "-q"])
        csv = self.path("p.csv")
        analyze(["particles", self.run_h5, "--frames", "-1", "-o", csv, "-q"])
        table = np.genfromtxt(csv, delimiter=",", names=True)
        grids, _ = self.particle_grids(self.path("fields.xdmf"))
        self.assertEqual(len(grids), 2)
        attrs = {a.get("Name"): a for a in grids[-1].findall("Attribute") if a.get("Center") == "Node"}
        self.assertEqual(sorted(attrs), sorted(["velocity"] + FIELDS))
        with h5py.File(parts, "r") as f:
            for name in FIELDS:
                file, dataset, start = heavy(attrs[name].find("DataItem"), self.dir)
                self.assertIsNone(start)
                self.assertEqual(os.path.realpath(file), os.path.realpath(parts))
                column = "Z" if name == "coordination" else name
                np.testing.assert_allclose(f[dataset][()], table[column], rtol=1e-12, err_msg=name)
            np.testing.assert_allclose(f["frames/4/velocity"][()], self.vel[4], rtol=1e-6)


@unittest.skipUnless(HAVE_PARAVIEW, "pvpython or xvfb-run missing (WITH_PARAVIEW=1 scripts/install-deps)")
class ParaView(Trajectory):
    def test_paraview_opens_trajectory_and_particle_values(self):
        analyze(["xdmf", self.run_h5, "--xdmf2", "-o", self.path("v2.xdmf"), "-q"])
        analyze(["xdmf", self.run_h5, "--particles", self.path("fields.h5"), "-q"])
        checks = [("run.xdmf", "auto", "velocity"), ("run.xdmf", "Xdmf3ReaderT", "velocity"),
                  ("v2.xdmf", "XDMFReader", "velocity"), ("fields.xdmf", "auto", "q6")]
        reports = paraview(*[(self.path(f), r, c, self.path(f"{k}.png")) for k, (f, r, c) in enumerate(checks)])
        n = self.pos.shape[1]
        for k, ((xdmf, reader, colour), r) in enumerate(zip(checks, reports)):
            with self.subTest(xdmf=xdmf, reader=reader):
                if reader == "auto":
                    self.assertTrue(r["reader"].startswith("Xdmf3Reader"), r["reader"])
                np.testing.assert_allclose(r["times"], self.times, rtol=1e-12)
                for t, (particles, walls) in enumerate(r["frames"]):
                    self.assertEqual((particles["points"], particles["cells"]), (n, n))
                    np.testing.assert_allclose(particles["first"], self.pos[t, 0], rtol=1e-6)
                    self.assertIn(colour, particles["point_arrays"])
                    self.assertAlmostEqual(particles["field"]["zlo"], self.walls[t, 0], delta=1e-15)
                    self.assertAlmostEqual(particles["field"]["zhi"], self.walls[t, 1], delta=1e-15)
                    self.assertEqual((walls["points"], walls["cells"]), (8, 2))
                    if xdmf == "fields.xdmf":
                        for name in FIELDS:
                            self.assertIn(name, particles["point_arrays"])
                assert_not_blank(self, self.path(f"{k}.png"))


if __name__ == "__main__":
    unittest.main()
