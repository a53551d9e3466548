"""H5MD written by MDAnalysis's H5MDWriter (Debian's python3-mdanalysis) through
granvdw-analyze (run by CTest with Debian's python3).

MDAnalysis names its particles group `trajectory`, writes lengths in
Angstrom as float32, the box as a [frames, 3, 3] matrix and every box
periodic (so the walls come from --walls). The frames of the LAMMPS fixture,
written by MDAnalysis and as our own H5MD in metres, give the same
`granvdw-analyze particles` CSV, byte for byte: the reader's Angstrom factor
is the same 1e-10 as numpy's here."""
import os
import sys
import unittest
import warnings

import h5py
import numpy as np

sys.path.insert(0, os.path.join(os.environ["GRANVDW_SOURCE_DIR"], "tests", "cli"))
from simtest import TempDirTest  # noqa: E402
from test_lammps_dump import CUSTOM, analyze, particles_csv, positions, read_dump  # noqa: E402

with warnings.catch_warnings():
    warnings.simplefilter("ignore")  # MDAnalysis 2.4 imports the deprecated xdrlib
    import MDAnalysis as mda
    from MDAnalysis.coordinates.memory import MemoryReader

ANGSTROM = 1e-10


def fixture_in_angstrom():
    """Positions [frames, N, 3] and edges (3,) of the LAMMPS fixture, float32 in Angstrom."""
    frames = read_dump(CUSTOM)
    pos = np.stack([positions(fr) / ANGSTROM for fr in frames]).astype(np.float32)
    edges = ((frames[0]["hi"] - frames[0]["lo"]) / ANGSTROM).astype(np.float32)
    return pos, edges


def write_mdanalysis(path, pos, edges):
    u = mda.Universe.empty(pos.shape[1])
    u.load_new(pos, format=MemoryReader, dimensions=np.concatenate([edges, [90, 90, 90]]).astype(np.float32))
    u.trajectory.units = {"time": "ps", "length": "Angstrom"}
    with mda.Writer(path, n_atoms=pos.shape[1]) as w:
        for _ in u.trajectory:
            w.write(u)


def write_ours(path, pos, edges):
    """Our layout in metres: the same float32 numbers times 1e-10."""
    with h5py.File(path, "w") as f:
        f.create_group("h5md").attrs["version"] = np.array([1, 1], dtype="i4")
        box = f.create_group("particles/all/box")
        box.attrs["dimension"] = 3
        box.attrs["boundary"] = np.array([b"periodic", b"periodic", b"none"])
        box.create_dataset("edges", data=edges.astype(np.float64) * ANGSTROM).attrs["unit"] = "m"
        g = f.create_group("particles/all/position")
        g["step"] = np.arange(len(pos), dtype="i8")
        g.create_dataset("value", data=pos.astype(np.float64) * ANGSTROM).attrs["unit"] = "m"
        w = f.create_group("observables/wall_position")
        w["step"] = np.arange(len(pos), dtype="i8")
        walls = np.tile([0.0, float(edges[2]) * ANGSTROM], (len(pos), 1))
        w.create_dataset("value", data=walls).attrs["unit"] = "m"


class MDAnalysisH5md(TempDirTest):
    def setUp(self):
        super().setUp()
        self.pos, self.edges = fixture_in_angstrom()
        self.mda = self.path("mda.h5md")
        write_mdanalysis(self.mda, self.pos, self.edges)
        self.walls = "0,%r" % float(self.edges[2])

    def test_the_file_is_what_mdanalysis_writes(self):
        with h5py.File(self.mda, "r") as f:
            self.assertEqual(list(f["particles"]), ["trajectory"])
            self.assertEqual(f["particles/trajectory/position/value"].attrs["unit"], "Angstrom")
            self.assertEqual(f["particles/trajectory/box/edges/value"].shape, (len(self.pos), 3, 3))

    def test_same_particles_as_our_h5md(self):
        ours = self.path("ours.h5")
        write_ours(ours, self.pos, self.edges)
        want = particles_csv(ours, self.path("ours.csv"), "--diameter", "70um")
        got = particles_csv(self.mda, self.path("mda.csv"), "--diameter", "70um", "--walls", self.walls)
        self.assertEqual(len(got.splitlines()), 1 + self.pos.shape[0] * self.pos.shape[1])
        self.assertEqual(got, want)
        # --group naming the only group is the default.
        again = particles_csv(self.mda, self.path("again.csv"), "--diameter", "70um", "--walls", self.walls,
                              "--group", "trajectory")
        self.assertEqual(again, want)

    def test_periodic_box_needs_the_walls(self):
        p = analyze(["particles", self.mda, "--diameter", "70um", "-q", "-o", self.path("x.csv")])
        self.assertEqual(p.returncode, 1)
        self.assertIn("/particles/trajectory/box: is periodic in z", p.stderr)
        self.assertIn("--walls ZLO,ZHI", p.stderr)

    def test_xdmf_points_into_its_group(self):
        # ParaView reads the positions where the XDMF says they are: MDAnalysis's
        # group, in its Angstrom, with the box in the same unit.
        out = self.path("mda.xdmf")
        p = analyze(["xdmf", self.mda, "--walls", self.walls, "-q", "-o", out])
        self.assertEqual(p.returncode, 0, p.stderr)
        with open(out) as f:
            text = f.read()
        self.assertIn("mda.h5md:/particles/trajectory/position/value", text)
        self.assertNotIn("/particles/all/", text)
        self.assertIn('Precision="4"', text)
        self.assertIn(">%.0f</DataItem>" % float(self.edges[0]), text)  # lx, Angstrom

    def test_groups(self):
        with h5py.File(self.mda, "r+") as f:
            f.create_group("particles/solvent")
        p = analyze(["particles", self.mda, "--diameter", "70um", "--walls", self.walls, "-q",
                     "-o", self.path("x.csv")])
        self.assertEqual(p.returncode, 1)
        self.assertIn("mda.h5md: has several particles groups (solvent, trajectory): choose one with --group",
                      p.stderr)
        p = analyze(["particles", self.mda, "--diameter", "70um", "--walls", self.walls, "--group", "water",
                     "-q", "-o", self.path("x.csv")])
        self.assertEqual(p.returncode, 1)
        self.assertIn("no particles group 'water' (--group); the file has: solvent, trajectory", p.stderr)
        p = analyze(["particles", self.mda, "--diameter", "70um", "--walls", self.walls, "--group", "trajectory",
                     "-q", "-o", self.path("x.csv")])
        self.assertEqual(p.returncode, 0, p.stderr)


if __name__ == "__main__":
    unittest.main()
