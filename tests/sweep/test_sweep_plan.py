"""The points a sweep file makes (workflow/sweep.py): grid, protocols and
the start of each run."""
import os
import sys
import tempfile
import textwrap
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "workflow"))
sys.path.insert(0, os.path.join(HERE, "..", "..", "workflow", "scripts"))
from sweep import Sweep, SweepError  # noqa: E402
import point  # noqa: E402


def sweep(text):
    """The Sweep of a sweep file written with a base.toml beside it."""
    with tempfile.TemporaryDirectory() as d:
        with open(os.path.join(d, "base.toml"), "w") as f:
            f.write("[run]\nsteps = 100\n")
        path = os.path.join(d, "sweep.toml")
        with open(path, "w") as f:
            f.write(textwrap.dedent(text))
        return Sweep(path)


GRID = """
    base = "base.toml"
    [grid]
    amplitude = [0.5, 0.3, 0.4]
    filling_fraction = [0.16]
    restitution = [0.8, 0.9]
    protocols = %s
    [runs]
    "run.steps" = 1000
    [runs.anneal]
    "run.steps" = 500
"""


class Plan(unittest.TestCase):
    def test_grid_and_names(self):
        s = sweep(GRID % '["random"]')
        self.assertEqual(len(s.points), 6)
        p = s.by_name["A0.3_fil0.16_res0.8_s1_random"]
        self.assertEqual(p.values, {"amplitude": 0.3, "filling_fraction": 0.16, "restitution": 0.8, "seed": 1})
        self.assertIn("drive.amplitude=0.3", p.overrides)
        self.assertIn("contact.restitution=0.8", p.overrides)
        self.assertIn("init.mode=random", p.overrides)
        self.assertIn("run.steps=1000", p.overrides)
        self.assertEqual(p.meta(), ["A_d=0.3", "phi=0.16", "eps=0.8", "seed=1"])

    def test_anneal_starts_from_the_nearest_higher_homogeneous_run(self):
        s = sweep(GRID % '["random", "anneal"]')
        anneal = {p.values["amplitude"]: p for p in s.points
                  if p.protocol == "anneal" and p.values["restitution"] == 0.9}
        self.assertEqual(sorted(anneal), [0.3, 0.4])  # the top one would repeat the random run
        # Candidates nearest A first, anneal before random at each A; the
        # first classified homogeneous starts the run (point.py).
        self.assertEqual(anneal[0.4].candidates, [("A0.5_fil0.16_res0.9_s1_random", 0.5)])
        self.assertEqual(anneal[0.3].candidates, [("A0.4_fil0.16_res0.9_s1_anneal", 0.4),
                                                  ("A0.4_fil0.16_res0.9_s1_random", 0.4),
                                                  ("A0.5_fil0.16_res0.9_s1_random", 0.5)])
        o = anneal[0.3].overrides
        self.assertFalse([x for x in o if x.startswith("init.mode") or x.startswith("init.from")])
        self.assertIn("run.steps=500", o)  # the protocol's own override wins
        self.assertNotIn("run.steps=1000", o)
        self.assertTrue(s.require_steady())
        relaxed = sweep(GRID % '["random", "anneal"]' + "\n[anneal]\nrequire_steady = false\n")
        self.assertFalse(relaxed.require_steady())
        with self.assertRaises(SweepError):
            sweep(GRID % '["random", "anneal"]' + "\n[anneal]\nrequire_stedy = false\n")

    def test_anneal_alone_starts_the_chain_from_a_random_gas(self):
        s = sweep(GRID % '["anneal"]')
        top = s.by_name["A0.5_fil0.16_res0.9_s1_anneal"]
        self.assertEqual(top.source, "")
        self.assertEqual(top.candidates, [])
        self.assertIn("init.mode=random", top.overrides)
        self.assertEqual(s.by_name["A0.4_fil0.16_res0.9_s1_anneal"].candidates,
                         [("A0.5_fil0.16_res0.9_s1_anneal", 0.5)])

    def test_swap_pairs_mirrored_amplitudes(self):
        s = sweep(GRID % '["random", "swap"]')
        swap = {p.values["amplitude"]: (p.source, p.source_amplitude) for p in s.points
                if p.protocol == "swap" and p.values["restitution"] == 0.9}
        self.assertEqual(swap, {0.3: ("A0.5_fil0.16_res0.9_s1_random", 0.5),
                                0.5: ("A0.3_fil0.16_res0.9_s1_random", 0.3)})

    def test_bad_sweeps_are_refused(self):
        with self.assertRaises(SweepError):
            sweep(GRID % '["swap"]')  # nothing to swap from
        with self.assertRaises(SweepError):
            sweep(GRID % '["quench"]')
        with self.assertRaises(SweepError):
            sweep('base = "b.toml"\n[grid]\namplitude = [0.3]\n')  # no filling fraction
        with self.assertRaises(SweepError):
            sweep('base = "b.toml"\nbsae = 1\n[grid]\namplitude = [0.3]\nfilling_fraction = [0.1]\n')

    def test_what_was_taken_silently_is_refused_by_name(self):
        cases = [
            ('base = "missing.toml"\n[grid]\namplitude = [0.3]\nfilling_fraction = [0.1]\n', "no such file"),
            (GRID % '["random"]' + '\n[classify]\nlsat = 7\n', "unknown [classify] keys lsat"),
            (GRID % '["random"]' + '\n[simulate]\nthread = 2\n', "unknown [simulate] keys thread"),
            (GRID.replace('"run.steps" = 1000', '"drive.amplitude" = 0.4') % '["random"]',
             "[runs] sets drive.amplitude"),
            (GRID.replace('"run.steps" = 500', '"init.seed" = 3') % '["random"]', "[runs.anneal] sets init.seed"),
            (GRID.replace("[0.5, 0.3, 0.4]", "[0.3, 0.3]") % '["random"]', "lists a value twice"),
        ]
        for text, message in cases:
            with self.subTest(message=message):
                with self.assertRaises(SweepError) as e:
                    sweep(text)
                self.assertIn(message, str(e.exception))

    def test_near_equal_values_name_two_points(self):
        s = sweep(GRID.replace("[0.5, 0.3, 0.4]", "[0.35, 0.3500001]") % '["random"]')
        self.assertEqual(len(s.points), 4)
        self.assertIn("A0.3500001_fil0.16_res0.9_s1_random", s.by_name)
        self.assertIn("A0.35_fil0.16_res0.9_s1_random", s.by_name)

    def test_classify_arguments(self):
        s = sweep(GRID % '["random"]' + '\n[classify]\nlast = 7\nthreshold = ["free_fraction_min=0.05"]\n')
        self.assertEqual(s.classify_args(), ["--last", "7", "--threshold", "free_fraction_min=0.05"])


class AnnealStart(unittest.TestCase):
    """point.py picks the first candidate classified homogeneous (and steady)."""

    def test_first_verified_homogeneous_candidate(self):
        import json
        with tempfile.TemporaryDirectory() as d:
            os.makedirs(os.path.join(d, "points"))
            reports = {"a": ("PC-G", True), "b": ("homogeneous-gas", False), "c": ("homogeneous-liquid", True)}
            for name, (label, steady) in reports.items():
                with open(os.path.join(d, "points", name + ".json"), "w") as f:
                    json.dump({"label": label, "steady": {"checked": True, "steady": steady}}, f)
            cwd = os.getcwd()
            os.chdir(d)
            try:
                self.assertEqual(point.homogeneous_start(["a=0.4", "b=0.5", "c=0.6"], True), ("c", "0.6", None))
                self.assertEqual(point.homogeneous_start(["a=0.4", "b=0.5", "c=0.6"], False), ("b", "0.5", None))
                name, _, why = point.homogeneous_start(["a=0.4", "b=0.5", "x=0.7"], True)
                self.assertIsNone(name)
                self.assertIn("a: PC-G", why)
                self.assertIn("b: homogeneous-gas, not steady", why)
                self.assertIn("x: no classification", why)
            finally:
                os.chdir(cwd)


if __name__ == "__main__":
    unittest.main()
