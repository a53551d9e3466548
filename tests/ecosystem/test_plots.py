"""The plotting scripts (scripts/plot_*.py) on a small run: what their axes
say. Each script's main() runs here with its figure caught before saving."""
import contextlib
import importlib
import io
import os
import subprocess
import sys
import unittest

import numpy as np

SOURCE = os.environ["GRANVDW_SOURCE_DIR"]
sys.path.insert(0, os.path.join(SOURCE, "tests", "cli"))
sys.path.insert(0, os.path.join(SOURCE, "scripts"))
from simtest import sim  # noqa: E402

ANALYZE = os.environ["GRANVDW_ANALYZE"]


def analyze(args):
    p = subprocess.run([ANALYZE] + list(args), capture_output=True, text=True)
    if p.returncode != 0:
        raise AssertionError(f"granvdw-analyze {' '.join(args)} exited {p.returncode}:\n{p.stderr}")


def figure_of(script, args):
    """Runs scripts/SCRIPT.py main() with ARGS; returns the figure it saves."""
    module = importlib.import_module(script)
    caught = []
    module.save = lambda fig, prefix: caught.append(fig) or []
    argv, sys.argv = sys.argv, [script] + list(args)
    try:
        module.main()
    finally:
        sys.argv = argv
    fig = caught[0]
    fig.canvas.draw()
    return fig


class Plots(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        import tempfile
        cls._dir = tempfile.TemporaryDirectory()
        d = cls._dir.name
        cls.traj = os.path.join(d, "run.h5")
        sim(["-o", cls.traj], ["drive.amplitude=0.46", "vdw.hamaker=4e-19", "vdw.h0=1e-10"])
        cls.obs = os.path.join(d, "obs.h5")
        analyze(["observables", cls.traj, "--frames=:", "-o", cls.obs, "-q", "--rdf-max", "4"])
        cls.csv = os.path.join(d, "p.csv")
        analyze(["particles", cls.traj, "--frames", "-1", "-o", cls.csv, "-q"])

    @classmethod
    def tearDownClass(cls):
        cls._dir.cleanup()

    def test_label_series_bands_and_evidence_in_seconds(self):
        import h5py
        series = os.path.join(self._dir.name, "labels.csv")
        with h5py.File(self.traj, "r") as f:
            t = f["particles/all/position/time"][()]
        analyze(["classify", self.traj, "--series", str((t[-1] - t[0]) / 2), "--spacing", "0", "-o", series])
        fig = figure_of("plot_label_series", [series])
        band, frac, phi = fig.axes[:3]
        self.assertEqual(phi.get_xlabel(), "time (s)")
        with open(series) as f:
            rows = len(f.readlines()) - 1
        self.assertGreaterEqual(rows, 2)
        self.assertEqual(len(band.collections), rows)  # one band per window
        self.assertEqual([t.get_text() for t in band.get_yticklabels()], ["labels"])
        self.assertIn("free particles (gas)", [t.get_text() for t in frac.get_legend().get_texts()])
        self.assertEqual({t.get_text().strip() for t in phi.texts}, {"RCP", "crystal"})

    def test_phase_diagram_keeps_models_apart_and_says_when_no_contour_falls(self):
        d = self._dir.name
        table = os.path.join(d, "table.csv")
        with open(table, "w") as f:
            f.write("A_d,phi,eps,hamaker,g,h0,damping_mass,label,protocol\n"
                    "0.4,0.16,0.9,8e-20,0,2e-10,reduced,RCP-G,random\n"
                    "0.5,0.16,0.9,8e-20,0,2e-10,reduced,homogeneous-gas,random\n"
                    "0.5,0.16,0.9,8e-20,0,3e-10,particle,PC-G,random\n"
                    "0.6,0.16,0.9,8e-20,0,3e-10,particle,homogeneous-gas,random\n")
        scale = os.path.join(d, "scale.csv")
        with open(scale, "w") as f:
            f.write("A_d,phi,ln_ratio\n" + "".join(f"{a},{p},{2 + a + p}\n" for p in (0.1, 0.2) for a in (0.3, 0.6)))
        err = io.StringIO()
        with contextlib.redirect_stderr(err):
            fig = figure_of("plot_phase_diagram", [table, "--damping-mass", "particle", "--h0", "3e-10",
                                                   "--energy-scale", scale])
        ax = fig.axes[0]
        self.assertEqual(sorted(tuple(c.get_offsets()[0]) for c in ax.collections), [(0.5, 0.16), (0.6, 0.16)])
        self.assertIn("particle mass", ax.get_title())
        self.assertIn("no contour", " ".join(t.get_text() for t in ax.texts))
        self.assertIn("none of the contours", err.getvalue())

    def test_a_python_without_h5py_is_named(self):
        # -S: no site-packages, as a python3 first on PATH that is not Debian's.
        p = subprocess.run(["/usr/bin/python3", "-S", os.path.join(SOURCE, "scripts", "plot_run.py"), self.obs],
                           capture_output=True, text=True)
        self.assertEqual(p.returncode, 1)
        self.assertIn("has no h5py", p.stderr)
        self.assertIn("/usr/bin/python3", p.stderr)
        self.assertNotIn("Traceback", p.stderr)

    def test_heatmap_columns_are_equally_wide_around_their_amplitudes(self):
        import shutil
        import h5py
        observables = []
        for amp in (0.3, 0.4, 0.6):  # unevenly spaced: a gap between 0.4 and 0.6
            run = os.path.join(self._dir.name, f"run{amp}.h5")
            shutil.copy(self.traj, run)
            with h5py.File(run, "a") as f:
                f["parameters/drive"].attrs["amplitude"] = amp
            obs = os.path.join(self._dir.name, f"obs{amp}.h5")
            shutil.copy(self.obs, obs)
            with h5py.File(obs, "a") as f:
                f.attrs["source"] = run
            observables.append(obs)
        fig = figure_of("plot_heatmaps", observables)
        mesh = fig.axes[0].collections[0]
        x = np.unique(np.round(mesh.get_coordinates()[..., 0], 12))
        np.testing.assert_allclose(x, [0.25, 0.35, 0.45, 0.55, 0.65])
        mask = np.ma.getmaskarray(mesh.get_array()).reshape(-1, 5)
        # Columns: the three runs at 0, 2, 4; between them an empty one (of no width between the
        # neighbours 0.3 and 0.4, 0.1 wide in the gap between 0.4 and 0.6).
        self.assertTrue(mask[:, 1].all() and mask[:, 3].all())
        self.assertFalse(mask[:, 0].all() or mask[:, 2].all() or mask[:, 4].all())

    def test_phi_loc_time_in_seconds_with_named_references(self):
        fig = figure_of("plot_phi_loc_time", [self.obs])
        ax_e, ax_p = fig.axes[:2]
        self.assertEqual(ax_e.get_ylabel(), "time (s)")
        self.assertLess(ax_p.get_ylim()[1], 0.01)  # 2000 steps of 1 us, not 2000
        self.assertRegex(ax_e.get_xlabel(), r"^energy \((pJ|nJ|fJ|\u00b5J)\)$")
        self.assertEqual(ax_e.xaxis.get_offset_text().get_text(), "")
        texts = [t.get_text() for t in ax_p.texts]
        self.assertIn("RCP 0.64", texts)
        self.assertIn("fcc/hcp 0.74", texts)

    def test_energy_in_scaled_units_without_offset(self):
        fig = figure_of("plot_energy", [self.traj])
        for ax in fig.axes:
            self.assertEqual(ax.yaxis.get_offset_text().get_text(), "", ax.get_ylabel())
            self.assertRegex(ax.get_ylabel(), r"\((pJ|nJ|fJ|\u00b5J|aJ)\)$")
            top = max(np.abs(line.get_ydata()).max() for line in ax.get_lines())
            self.assertTrue(1 <= top < 1000, (ax.get_ylabel(), top))

    def test_snapshot_greys_out_particles_with_few_neighbours(self):
        fig = figure_of("plot_snapshot", [self.csv, "--run", self.traj, "--slice", "0", "--color", "q6"])
        disks = fig.axes[0].collections[0]
        colours = disks.get_facecolors()
        data = np.genfromtxt(self.csv, delimiter=",", names=True)
        few = data["Z"][np.argsort(-data["y"])] < 3
        self.assertTrue(few.any() and (~few).any(), "the run should have both")
        import matplotlib.colors
        grey = matplotlib.colors.to_rgba("lightgrey")
        np.testing.assert_allclose(colours[few], np.tile(grey, (few.sum(), 1)))
        self.assertFalse(np.any(np.all(np.isclose(colours[~few], grey), axis=1)))

    def test_snapshot_slice_walls_and_time(self):
        import h5py
        fig = figure_of("plot_snapshot", [self.csv, "--run", self.traj, "--slice", "2"])
        ax = fig.axes[0]
        data = np.genfromtxt(self.csv, delimiter=",", names=True)
        middle = 0.5 * (data["y"].min() + data["y"].max())
        inside = np.abs(data["y"] - middle) <= 1.0 * 70e-6
        self.assertEqual(len(ax.collections[0].get_offsets()), inside.sum())
        self.assertLess(inside.sum(), len(data))
        with h5py.File(self.traj, "r") as f:
            zlo, zhi = f["observables/wall_position/value"][-1]
            t = f["particles/all/position/time"][-1]
        walls = sorted(line.get_ydata()[0] for line in ax.get_lines())
        np.testing.assert_allclose(walls, [zlo / 70e-6, zhi / 70e-6], rtol=1e-9)
        self.assertIn("t = %.3g s" % t, ax.get_title())
        self.assertIn("phi", fig.axes[1].get_ylabel())

    def test_run_distribution_and_profile(self):
        fig = figure_of("plot_run", [self.obs])
        left, right = fig.axes[:2]
        self.assertEqual(left.get_yscale(), "log")
        self.assertEqual({t.get_text().strip() for t in left.texts}, {"RCP 0.64", "crystal 0.74"})
        self.assertEqual(right.get_xlabel(), "x / d")
        import h5py
        with h5py.File(self.obs, "r") as f:
            phi = f["profiles/x/filling_fraction"][()]
        np.testing.assert_allclose(right.get_lines()[0].get_ydata(), phi)

    def test_gr_marks_the_plateau_of_the_z_profile(self):
        fig = figure_of("plot_gr", [self.obs])
        labels = [line.get_label() for line in fig.axes[0].get_lines()]
        self.assertTrue(any("n(z)" in label for label in labels), labels)

    def test_gr_takes_labels_in_file_order(self):
        fig = figure_of("plot_gr", [self.obs, self.obs, "--label", "zeta", "--label", "alpha"])
        labels = [line.get_label() for line in fig.axes[0].get_lines()]
        self.assertEqual([label for label in labels if label in ("zeta", "alpha")], ["zeta", "alpha"])


if __name__ == "__main__":
    unittest.main()
