"""The extended XYZ of `granvdw-analyze xyz` read by ASE (Debian's
python3-ase), as OVITO and ASE users would: positions, cell, its origin, pbc
and every per-particle column come back as written, and no column is taken
for one of ASE's own (Z would become atomic numbers)."""
import os
import subprocess
import sys
import unittest

import h5py
import numpy as np

SOURCE = os.environ["GRANVDW_SOURCE_DIR"]
sys.path.insert(0, os.path.join(SOURCE, "tests", "cli"))
from simtest import TempDirTest, sim  # noqa: E402

ANALYZE = os.environ["GRANVDW_ANALYZE"]
COLUMNS = {"coordination": "Z", "q4": "q4", "q6": "q6", "w4": "w4", "w6": "w6", "q4bar": "q4bar",
           "q6bar": "q6bar", "xi": "xi", "solid": "solid", "cluster": "cluster", "volume": "volume",
           "phi_loc": "phi_loc"}
INTEGER = {"coordination", "xi", "solid", "cluster"}


def analyze(args):
    p = subprocess.run([ANALYZE] + list(args), capture_output=True, text=True)
    if p.returncode != 0:
        raise AssertionError(f"granvdw-analyze {' '.join(args)} exited {p.returncode}:\n{p.stderr}")


class AseReadsExtendedXyz(TempDirTest):
    def test_round_trip(self):
        import ase.io
        run = self.path("run.h5")
        sim(["-o", run], ["drive.amplitude=0.46"])
        xyz, csv = self.path("run.xyz"), self.path("run.csv")
        analyze(["xyz", run, "--frames", ":", "-o", xyz, "-q"])
        analyze(["particles", run, "--frames", ":", "-o", csv, "-q"])
        table = np.genfromtxt(csv, delimiter=",", names=True)
        with h5py.File(run, "r") as f:
            pos = f["particles/all/position/value"][()]
            steps = f["particles/all/position/step"][()]
            edges = f["particles/all/box/edges"][()]
            walls = f["observables/wall_position"]
            w = walls["value"][()][np.searchsorted(walls["step"][()], steps)]
            d = f["parameters/particles"].attrs["diameter"]
        frames = ase.io.read(xyz, index=":", format="extxyz")
        self.assertEqual(len(frames), len(steps))
        n = pos.shape[1]
        for k, atoms in enumerate(frames):
            rows = table[table["frame"] == k]
            self.assertEqual(len(atoms), n)
            np.testing.assert_allclose(atoms.positions, pos[k], rtol=1e-6)
            np.testing.assert_allclose(atoms.cell.array, np.diag([edges[0], edges[1], w[k, 1] - w[k, 0]]),
                                       rtol=1e-12)
            self.assertEqual(list(atoms.pbc), [True, True, False])
            np.testing.assert_allclose(atoms.info["Origin"], [0, 0, w[k, 0]], atol=1e-18)
            self.assertEqual((atoms.info["step"], atoms.info["frame"]), (steps[k], k))
            # A neutral species: ASE's dummy element, not an atom of some element.
            self.assertEqual(set(atoms.get_chemical_symbols()), {"X"})
            np.testing.assert_array_equal(atoms.numbers, 0)
            np.testing.assert_array_equal(atoms.arrays["id"], np.arange(n))
            np.testing.assert_allclose(atoms.arrays["radius"], d / 2, rtol=1e-12)
            for name, column in COLUMNS.items():
                got = atoms.arrays[name]
                self.assertEqual(got.dtype.kind, "i" if name in INTEGER else "f", name)
                np.testing.assert_allclose(got, rows[column], rtol=1e-12, err_msg=name)
        self.assertNotIn("Z", frames[0].arrays)

    def test_reduced_units_are_not_called_si(self):
        """A file without length units: the outputs say reduced, not SI or m."""
        import ase.io
        src = self.path("reduced.h5")
        rng = np.random.default_rng(3)
        pos = rng.uniform(0.5, 9.5, (60, 3))
        with h5py.File(src, "w") as f:  # no unit attributes anywhere: reduced units
            f.create_group("h5md").attrs["version"] = np.array([1, 1], dtype="i4")
            box = f.create_group("particles/all/box")
            box.attrs["dimension"] = 3
            box.attrs["boundary"] = np.array([b"periodic", b"periodic", b"none"], dtype="S8")
            box.create_dataset("edges", data=np.array([10.0, 10.0, 10.0]))
            g = f.create_group("particles/all/position")
            g.create_dataset("step", data=np.array([0], dtype="i8"))
            g.create_dataset("time", data=np.array([0.0]))
            g.create_dataset("value", data=pos[None])
        xyz = self.path("reduced.xyz")
        analyze(["xyz", src, "--diameter", "1", "-o", xyz, "-q"])
        atoms = ase.io.read(xyz, format="extxyz")
        self.assertEqual(atoms.info["units"], "reduced")
        np.testing.assert_allclose(atoms.positions, pos, rtol=1e-12)
        obs = self.path("reduced_obs.h5")
        analyze(["observables", src, "--diameter", "1", "-o", obs, "-q", "--rdf-max", "2"])
        with h5py.File(obs, "r") as f:
            self.assertEqual(f.attrs["units"], b"reduced")
            for name in ("frames/wall_bottom", "rdf/r", "frames/time"):
                self.assertEqual(f[name].attrs["unit"], b"1", name)
        si = self.write_si_copy(src, pos)
        analyze(["xyz", si, "--diameter", "1um", "-o", xyz, "-q"])
        self.assertEqual(ase.io.read(xyz, format="extxyz").info["units"], "SI")
        analyze(["observables", si, "--diameter", "1um", "-o", obs, "-q", "--rdf-max", "2"])
        with h5py.File(obs, "r") as f:
            self.assertNotIn("units", f.attrs)
            self.assertEqual(f["frames/wall_bottom"].attrs["unit"], b"m")

    def write_si_copy(self, src, pos):
        """The same file with its lengths in um."""
        out = self.path("si.h5")
        with h5py.File(src, "r") as a, h5py.File(out, "w") as b:
            for k in a:
                a.copy(k, b)
            b["particles/all/position/value"].attrs["unit"] = np.bytes_("um")
            b["particles/all/box/edges"].attrs["unit"] = np.bytes_("um")
        return out


if __name__ == "__main__":
    unittest.main()
