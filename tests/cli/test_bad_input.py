"""Whatever a user types is refused with a clear one-line message and the
right status (1 bad input, 2 usage), writing nothing: `--set` values, the
configuration path, command lines of both programs, init.from frames.
The configuration-file cases are data/bad-configs (test_run_control)."""
import os
import subprocess
import unittest

import h5py
import numpy as np

from simtest import SIM, SOURCE, TempDirTest, sim

ANALYZE = os.environ["GRANVDW_ANALYZE"]
THESIS = os.path.join(SOURCE, "data", "thesis.toml")

# (--set values, text the message must hold). Each runs on data/thesis.toml
# plus the small system, so a key the file gives is blamed on the --set.
SET_CASES = [
    (["vdw.hamaker=inf"], "--set vdw.hamaker=inf: vdw.hamaker: must be a finite number, not inf"),
    (["vdw.hamaker=1e300"], "--set vdw.hamaker=1e300: vdw.hamaker: must lie in [0, 1e-17] J"),
    (["drive.frequency=inf"], "--set drive.frequency=inf: drive.frequency: must be a finite number"),
    (["init.speed=inf"], "--set init.speed=inf: init.speed: must be a finite number"),
    (["run.dt=nan"], "--set run.dt=nan: run.dt: must be a finite number, not nan"),
    (["particles.density=inf"], "--set particles.density=inf: particles.density: must be a finite number"),
    (["particles.density=1e30"], "particles.density: must lie in [1, 100000] kg/m^3"),
    # The file gives run.dt, the --set the stiffness: the stiffness is blamed.
    (["contact.stiffness=1e6"], "--set contact.stiffness=1e6: contact.stiffness: gives a collision time t_c"),
    (["contact.stiffness=1e6", "run.dt=1e-6"], "--set run.dt=1e-6: run.dt: dt = 1e-06 s gives only 0.1 steps"),
    (["vdw.h0=1e-4"], "--set vdw.h0=1e-4: vdw.h0: 0.0001 m must be below the vdW range vdw.range = 1.75e-05 m"),
    (["vdw.range=1e-10"], "--set vdw.range=1e-10: vdw.range: 1e-10 m must exceed vdw.h0 = 2e-10 m"),
    (["system.filling_fraction=1e-9"], "system.filling_fraction: gives N = 0 particles in the 12 x 10 x 10 d box"),
    (["box.lx=1e9"], "--set box.lx=1e9: box.lx: must be at most 1e+06 d"),
    (["box.lx=1e6", "box.ly=1e6", "system.n_particles=10"], "GiB of memory is available"),
    (["drive.frequency=1e5"], "drive.frequency: the wall speed A 2 pi f = 20.2319 m/s"),
    (["init.mode=file"], '--set init.mode=file: init.mode: mode "file" needs init.from'),
    # A newline would splice a second key into a TOML document.
    (["drive.amplitude=0.5\nbox.lx=3"], "--set drive.amplitude=0.5\\nbox.lx=3: contains a control character"),
    (["drive.amplitude=0.5\n[box]\nlx=3"], "contains a control character"),
    (["drive.amplitude=0.5\tx"], "contains a control character"),
    (["drive.amplitude=0.5 # [box] lx = 3", "drive.amplitude=1e400"],
     "--set drive.amplitude=1e400: drive.amplitude: 1e400 is out of range"),
    (["run.steps=99999999999999999999"], "run.steps: 99999999999999999999 is out of range"),
    (["drive.amplitude=big"], "--set drive.amplitude=big: drive.amplitude: expected a number"),
    (["drive.amplitude={lx = 3}"], "drive.amplitude: expected a number"),
    (["drive.amp=1"], "--set drive.amp=1: drive.amp: unknown key"),
    (["drive.amplitude"], "--set drive.amplitude: expected section.key=value"),
    (["amplitude=1"], "--set amplitude=1: expected section.key=value"),
]

# (program, arguments, status, text the one-line message must hold);
# CONFIG and OUT stand for data/thesis.toml and a trajectory path.
RUN = ["CONFIG", "-o", "OUT", "--dry-run"]
CLI_CASES = [
    ("sim", RUN + ["--threads", "99999999999999"], 2, "--threads: 99999999999999 is out of range"),
    ("sim", RUN + ["--threads", "100000"], 2, "--threads: 100000 is out of range: must be 1 to"),
    ("sim", RUN + ["--threads", "0"], 2, "--threads: 0 is out of range"),
    ("sim", RUN + ["--threads", "two"], 2, '--threads: "two" is not a whole number'),
    ("sim", RUN + ["--bogus"], 2, "--bogus"),
    ("sim", RUN + ["--resume", "--force"], 2, "--resume and --force exclude each other"),
    ("sim", ["CONFIG", "-o"], 2, "--output"),
    ("sim", ["CONFIG", "-o", ""], 2, "--output: must not be empty"),
    ("sim", ["CONFIG", "CONFIG", "-o", "OUT"], 2, "was not expected"),
    ("sim", [], 2, "config is required"),
    ("analyze", [], 2, "A subcommand is required"),
    ("analyze", ["observables"], 2, "input is required"),
    ("analyze", ["observables", "x.h5", "-o", "y.csv", "--threads", "100000"], 2, "--threads: 100000 is out of range"),
    ("analyze", ["observables", "x.h5", "-o", "y.csv", "--dc", "5"], 2, "--dc: 5 is out of range: must be in [-1, 1]"),
    ("analyze", ["particles", "x.h5", "-o", "y.csv", "--rc", "-1"], 2, "--rc: -1 is out of range: must be a positive"),
    ("analyze", ["classify", "x.h5", "--last", "0"], 2, "--last: 0 is out of range"),
    ("analyze", ["classify", "x.h5", "--xi-min", "-1"], 2, "--xi-min: -1 is out of range: must be a number >= 0"),
    ("analyze", ["classify", "x.h5", "--threads", "99999999999999"], 2, "--threads"),
]


class BadInput(TempDirTest):
    def assert_refused(self, p, status, text, out):
        self.assertEqual(p.returncode, status, p.stderr)
        self.assertIn(text, p.stderr)
        self.assertEqual(p.stderr.count("\n"), 1, "not one line: " + p.stderr)
        self.assertLess(len(p.stderr), 400, p.stderr)
        self.assertFalse(os.path.exists(out), "wrote a trajectory")
        self.assertFalse(os.path.exists(out + ".ckpt"), "wrote a checkpoint")

    def test_set_values(self):
        out = self.path("run.h5")
        for overrides, text in SET_CASES:
            with self.subTest(overrides=overrides):
                p = sim(["-o", out], overrides, check=False)
                self.assert_refused(p, 1, text, out)

    def test_set_still_accepts_good_values(self):
        p = sim(["-o", self.path("run.h5"), "--dry-run"],
                ["drive.amplitude = 0.3", "vdw.model=off", 'init.mode="random"', "run.steps=1_000"])
        self.assertEqual(p.returncode, 0, p.stderr)

    def test_errors_in_the_file_name_the_file(self):
        cfg = self.path("mine.toml")
        with open(cfg, "w") as f:
            f.write("[vdw]\nhamaker = inf\n")
        p = sim(["-o", self.path("run.h5")], config=cfg, check=False)
        self.assert_refused(p, 1, cfg + ": vdw.hamaker: must be a finite number", self.path("run.h5"))

    def test_command_lines(self):
        out = self.path("run.h5")
        for program, args, status, text in CLI_CASES:
            with self.subTest(program=program, args=args):
                cmd = [SIM if program == "sim" else ANALYZE]
                cmd += [{"CONFIG": THESIS, "OUT": out}.get(a, a) for a in args]
                p = subprocess.run(cmd, capture_output=True, text=True, cwd=self.dir)
                self.assert_refused(p, status, text, out)
                self.assertFalse(os.path.exists(self.path("y.csv")))

    def test_a_huge_omp_num_threads_is_capped_not_a_crash(self):
        # Once a segmentation fault in both programs, leaving a 0-frame file and a lock.
        env = dict(os.environ, OMP_NUM_THREADS="1000000")
        out = self.path("threads.h5")
        p = sim(["-o", out], check=False, env=env)
        self.assertEqual(p.returncode, 0, p.stderr)
        self.assertIn("OMP_NUM_THREADS asks for 1000000 threads", p.stderr)
        q = subprocess.run([ANALYZE, "observables", out, "--frames", "-1", "-o", self.path("o.h5"), "-q"],
                           capture_output=True, text=True, env=env)
        self.assertEqual(q.returncode, 0, q.stderr)
        self.assertIn("using", q.stderr)

    def test_help_and_version_still_print(self):
        for cmd in ([SIM, "--help"], [ANALYZE, "--help"], [ANALYZE, "observables", "--help"],
                    [SIM, "--version"], [ANALYZE, "--version"]):
            with self.subTest(cmd=cmd[1:]):
                p = subprocess.run(cmd, capture_output=True, text=True)
                self.assertEqual(p.returncode, 0, p.stderr)
                self.assertTrue("Usage" in p.stdout or "0." in p.stdout, p.stdout)
        p = subprocess.run([SIM, "--help"], capture_output=True, text=True)
        self.assertIn("--threads INT:1..", p.stdout)

    def test_configuration_paths(self):
        out = self.path("run.h5")
        cases = [(self.dir, "is a directory"),
                 (self.path("none.toml"), "cannot open configuration file: No such file or directory"),
                 ("/dev/zero", "is larger than 1 MiB")]
        if os.geteuid() != 0:  # root reads any file
            locked = self.path("locked.toml")
            open(locked, "w").close()
            os.chmod(locked, 0)
            cases.append((locked, "cannot open configuration file: Permission denied"))
        for path, text in cases:
            with self.subTest(path=path):
                p = subprocess.run([SIM, path, "-o", out, "--quiet"], capture_output=True, text=True, timeout=60)
                self.assert_refused(p, 1, path + ": " + text, out)


class BadStartFrames(TempDirTest):
    """init.mode = "file" refuses a frame that is no physical start, naming the
    file, the frame and the particles."""

    def make_start(self):
        start = self.path("start.h5")
        sim(["-o", start], ["run.steps=10", "output.snapshot_every=10"])
        return start

    def start_from(self, start):
        out = self.path("run.h5")
        p = sim(["-o", out, "--dry-run"], ['init.mode="file"', f'init.from="{start}"', "init.frame=0"], check=False)
        return p, out

    def test_an_untouched_frame_starts(self):
        p, _ = self.start_from(self.make_start())
        self.assertEqual(p.returncode, 0, p.stderr)

    def test_refused_frames(self):
        d = 70e-6

        def coincident(f):
            pos = f["particles/all/position/value"]
            pos[0, 7] = pos[0, 3] + np.array([0.1 * d, 0, 0], dtype=pos.dtype)

        def same_place(f):
            pos = f["particles/all/position/value"]
            pos[0, 9] = pos[0, 2]

        def below_wall(f):
            f["particles/all/position/value"][0, 5, 2] = -0.14 * d

        def nan_velocity(f):
            f["particles/all/velocity/value"][0, 2, 0] = np.nan

        def nan_position(f):
            f["particles/all/position/value"][0, 4, 1] = np.nan

        cases = [(coincident, "frame 0: particles 3 and 7 are 0.1 d apart; a start needs at least 0.5 d"),
                 (same_place, "frame 0: particles 2 and 9 are 0 d apart"),
                 (below_wall, "frame 0: particle 5 lies outside the wall gap"),
                 (nan_velocity, "frame 0: particle 2 has a non-finite velocity"),
                 (nan_position, "particle 4 has a non-finite coordinate")]
        for edit, text in cases:
            with self.subTest(case=edit.__name__):
                start = self.make_start()
                with h5py.File(start, "r+") as f:
                    edit(f)
                p, out = self.start_from(start)
                self.assertEqual(p.returncode, 1, p.stderr)
                self.assertIn(start, p.stderr)
                self.assertIn(text, p.stderr)
                self.assertFalse(os.path.exists(out))
                os.remove(start)
                os.remove(start + ".ckpt")


if __name__ == "__main__":
    unittest.main()
