"""Our trajectory read strictly by the H5MD 1.1 specification with plain h5py,
and a plain h5py-written H5MD file used as an initial state."""
import unittest

import h5py
import numpy as np

from simtest import TempDirTest, sim


def fixed_ascii(attr):
    """H5MD strings are fixed-length ASCII: h5py returns bytes (numpy S)."""
    return isinstance(attr, (bytes, np.bytes_)) or (
        isinstance(attr, np.ndarray) and attr.dtype.kind == "S")


def check_element(test, g, unit=None):
    """A time-dependent H5MD element: step, time, value of matching length."""
    for name in ("step", "time", "value"):
        test.assertIn(name, g, g.name)
    test.assertEqual(g["step"].dtype.kind, "i")
    test.assertEqual(g["time"].dtype.kind, "f")
    n = g["value"].shape[0]
    test.assertEqual(g["step"].shape, (n,))
    test.assertEqual(g["time"].shape, (n,))
    test.assertTrue(np.all(np.diff(g["step"][()]) > 0), g.name + " steps increase")
    if unit is not None:
        test.assertTrue(fixed_ascii(g["value"].attrs["unit"]))
        test.assertEqual(g["value"].attrs["unit"].decode(), unit)
    return n


class H5mdLayout(TempDirTest):
    def test_file_follows_h5md_1_1(self):
        out = self.path("run.h5")
        sim(["-o", out], ["drive.amplitude=0.46"])
        with h5py.File(out, "r") as f:
            self.assertEqual(list(f["h5md"].attrs["version"]), [1, 1])
            for g, a in (("h5md/author", "name"), ("h5md/creator", "name"), ("h5md/creator", "version")):
                self.assertTrue(fixed_ascii(f[g].attrs[a]), f"{g} @{a}")
            box = f["particles/all/box"]
            self.assertEqual(int(box.attrs["dimension"]), 3)
            self.assertTrue(fixed_ascii(box.attrs["boundary"]))
            self.assertEqual([b.decode() for b in box.attrs["boundary"]], ["periodic", "periodic", "none"])
            d = f["parameters/particles"].attrs["diameter"]
            edges = box["edges"][()]
            np.testing.assert_allclose(edges, [12 * d, 10 * d, 10 * d], rtol=1e-12)

            frames = check_element(self, f["particles/all/position"], "m")
            self.assertEqual(frames, 5)  # steps 0, 500, ..., 2000
            np.testing.assert_array_equal(f["particles/all/position/step"][()], [0, 500, 1000, 1500, 2000])
            np.testing.assert_allclose(f["particles/all/position/time"][()], np.arange(5) * 500e-6)
            check_element(self, f["particles/all/velocity"], "m s-1")
            pos = f["particles/all/position/value"][()]
            n = pos.shape[1]
            self.assertEqual(pos.shape, (5, n, 3))
            self.assertEqual(n, round(0.16 * 1200 / (np.pi / 6)))

            walls = f["observables/wall_position"]
            check_element(self, walls, "m")
            w = walls["value"][()]
            self.assertEqual(w.shape, (5, 2))
            t = walls["time"][()]
            A, omega, L = 0.46 * d, 2 * np.pi * 50, 10 * d
            np.testing.assert_allclose(w[:, 0], A * np.sin(omega * t), atol=1e-15)
            np.testing.assert_allclose(w[:, 1] - w[:, 0], L, rtol=1e-12)
            # Every particle between the walls, up to the soft overlap.
            z = pos[:, :, 2]
            self.assertTrue(np.all(z > w[:, :1] + 0.4 * d) and np.all(z < w[:, 1:] - 0.4 * d))
            self.assertTrue(np.all((pos[:, :, 0] >= 0) & (pos[:, :, 0] <= 12 * d)))

            for name in ("kinetic_energy", "elastic_energy", "vdw_energy", "total_energy",
                         "wall_work", "dissipated_energy"):
                self.assertEqual(check_element(self, f["observables/" + name], "J"), 21)
            for name in ("pair_contacts", "bonds", "max_overlap"):
                check_element(self, f["observables/" + name])
            self.assertIn("config", f["parameters"])
            self.assertTrue(fixed_ascii(f["parameters"].attrs["version"]))

    def test_initial_state_from_a_plain_h5py_file(self):
        # Written by "another program": no /parameters, no walls, float64, lengths in um.
        d = 70e-6
        src = self.path("other.h5")
        rng = np.random.default_rng(5)
        grid = np.stack(np.meshgrid(np.arange(5), np.arange(4), np.arange(4), indexing="ij"), -1).reshape(-1, 3)
        pos = (grid * 2.0 + 1.0) * d + rng.uniform(-0.2, 0.2, grid.shape) * d
        vel = rng.normal(0, 0.01, grid.shape)
        with h5py.File(src, "w") as f:
            f.create_group("h5md").attrs["version"] = np.array([1, 1], dtype="i4")
            box = f.create_group("particles/all/box")
            box.attrs["dimension"] = 3
            box.attrs["boundary"] = np.array([b"periodic", b"periodic", b"none"], dtype="S8")
            box.create_dataset("edges", data=np.array([12, 10, 10]) * d * 1e6).attrs["unit"] = np.bytes_("um")
            for name, data, unit in (("position", pos * 1e6, b"um"), ("velocity", vel, b"m s-1")):
                g = f.create_group("particles/all/" + name)
                g.create_dataset("step", data=np.array([7], dtype="i8"))
                g.create_dataset("time", data=np.array([7e-6]))
                g.create_dataset("value", data=data[None]).attrs["unit"] = np.bytes_(unit)
        out = self.path("run.h5")
        sim(["-o", out], ["init.mode=file", f"init.from={src}", "run.steps=0", "output.snapshot_every=1",
                          "drive.amplitude=0"])
        with h5py.File(out, "r") as f:
            got = f["particles/all/position/value"][0]
            self.assertEqual(got.shape, pos.shape)
            np.testing.assert_allclose(got, pos, rtol=1e-6)  # float32 trajectory
            np.testing.assert_allclose(f["particles/all/velocity/value"][0], vel, rtol=1e-5, atol=1e-9)
            self.assertEqual(int(f["parameters/system"].attrs["n_particles"]), len(pos))


if __name__ == "__main__":
    unittest.main()
