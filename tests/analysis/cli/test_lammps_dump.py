"""LAMMPS text dumps through granvdw-analyze (run by CTest with Debian's python3;
the executable comes in GRANVDW_ANALYZE).

The fixtures in lammps/ were written by a real LAMMPS run (Debian's lammps,
29 Sep 2021):  cd lammps && lmp -in in.granular -log none -screen none
(it also writes unwrapped.dump.gz, not committed). Where `lmp` is installed
the test runs it again and checks all three of its dumps.

Each dump is compared with our own H5MD file of the same frames, made here
from the numbers of the dump: `granvdw-analyze particles` writes the same
CSV, byte for byte (positions, Z, q6, phi_loc, ... to the last bit). Then a
table of damaged dumps, each refused (or read) with the message expected."""
import gzip
import os
import shutil
import subprocess
import sys
import unittest

import h5py
import numpy as np

sys.path.insert(0, os.path.join(os.environ["GRANVDW_SOURCE_DIR"], "tests", "cli"))
from simtest import TempDirTest  # noqa: E402

ANALYZE = os.environ["GRANVDW_ANALYZE"]
HERE = os.path.dirname(os.path.abspath(__file__))
FIXTURES = os.path.join(HERE, "lammps")
CUSTOM = os.path.join(FIXTURES, "custom.dump")  # z id radius x type y, units si
ATOM = os.path.join(FIXTURES, "atom.dump")      # dump atom: id type xs ys zs, no units
SCALED = {"xs": 0, "ys": 1, "zs": 2, "xsu": 0, "ysu": 1, "zsu": 2}


def analyze(args, **kw):
    return subprocess.run([ANALYZE] + [str(a) for a in args], capture_output=True, text=True, timeout=60, **kw)


def read_dump(path):
    """Frames as dicts: step, lo/hi (3,), columns by name (float arrays), in file order."""
    with open(path, "rb") as f:
        opener = gzip.open if f.read(2) == b"\x1f\x8b" else open
    with opener(path, "rt") as f:
        lines = f.read().splitlines()
    frames, i = [], 0
    while i < len(lines):
        if lines[i] != "ITEM: TIMESTEP":
            i += 2 if lines[i] in ("ITEM: UNITS", "ITEM: TIME") else 1
            continue
        step, n = int(lines[i + 1]), int(lines[i + 3])
        bounds = np.array([[float(v) for v in lines[i + 5 + a].split()] for a in range(3)])
        names = lines[i + 8].split()[2:]
        rows = [r.split() for r in lines[i + 9:i + 9 + n]]
        cols = {name: np.array([float(r[k]) for r in rows]) for k, name in enumerate(names)}
        frames.append(dict(step=step, lo=bounds[:, 0], hi=bounds[:, 1], cols=cols))
        i += 9 + n
    return frames


def positions(frame):
    """(N, 3) in dump units, sorted by id, with the reader's arithmetic."""
    c, lo, hi = frame["cols"], frame["lo"], frame["hi"]
    order = np.argsort(c["id"], kind="stable")
    for names in (("x", "y", "z"), ("xu", "yu", "zu"), ("xs", "ys", "zs"), ("xsu", "ysu", "zsu")):
        if all(n in c for n in names):
            break
    out = np.empty((len(order), 3))
    for a, n in enumerate(names):
        v = c[n][order]
        if n in SCALED:
            v = lo[a] + v * (hi[a] - lo[a])
        if a < 2:
            v = v - lo[a]
        out[:, a] = v
    return out


def write_h5md(path, frames, unit="m", scale=1.0, diameter=None):
    """Our own H5MD layout of the same frames (walls at the box bounds in z)."""
    f0 = frames[0]
    with h5py.File(path, "w") as f:
        f.create_group("h5md").attrs["version"] = np.array([1, 1], dtype="i4")
        box = f.create_group("particles/all/box")
        box.attrs["dimension"] = 3
        box.attrs["boundary"] = np.array([b"periodic", b"periodic", b"none"])
        e = box.create_dataset("edges", data=(f0["hi"] - f0["lo"]) * scale)
        g = f.create_group("particles/all/position")
        g.create_dataset("step", data=np.array([fr["step"] for fr in frames], dtype="i8"))
        v = g.create_dataset("value", data=np.stack([positions(fr) * scale for fr in frames]))
        w = f.create_group("observables/wall_position")
        w["step"] = np.array([fr["step"] for fr in frames], dtype="i8")
        wv = w.create_dataset("value", data=np.array([[fr["lo"][2], fr["hi"][2]] for fr in frames]) * scale)
        if unit is not None:
            for d in (e, v, wv):
                d.attrs["unit"] = unit
        if diameter is not None:
            f.create_group("parameters/particles").attrs["diameter"] = diameter


def particles_csv(src, out, *extra):
    p = analyze(["particles", src, "--frames", ":", "-q", "-o", out] + list(extra))
    if p.returncode != 0:
        raise AssertionError(p.stderr)
    with open(out) as f:
        return f.read()


class SameAsOurH5md(TempDirTest):
    def assert_same_csv(self, dump, dump_args, h5md_args=(), **h5md):
        frames = read_dump(dump)
        ref = self.path("ref.h5")
        write_h5md(ref, frames, **h5md)
        got = particles_csv(dump, self.path("dump.csv"), *dump_args)
        want = particles_csv(ref, self.path("ref.csv"), *h5md_args)
        self.assertEqual(len(got.splitlines()), 1 + len(frames) * len(frames[0]["cols"]["id"]))
        self.assertEqual(got, want)
        return got

    def test_dump_custom_in_si_units(self):
        frames = read_dump(CUSTOM)
        self.assertEqual(len(frames), 3)
        d = 2 * frames[0]["cols"]["radius"][0]
        # ITEM: UNITS si, the diameter from the radius column: no option needed.
        self.assert_same_csv(CUSTOM, [], diameter=d)

    def test_dump_atom_scaled_coordinates(self):
        self.assert_same_csv(ATOM, ["--length-unit", "si", "--diameter", "70um"], ["--diameter", "70um"])
        self.assert_same_csv(ATOM, ["--length-unit", "m", "--diameter", "70um"], ["--diameter", "70um"])

    def test_gzip_by_content_not_name(self):
        want = particles_csv(CUSTOM, self.path("plain.csv"))
        for name in ("custom.dump.gz", "custom.h5"):  # the name says nothing
            gz = self.path(name)
            with open(CUSTOM, "rb") as f, gzip.open(gz, "wb") as g:
                g.write(f.read())
            self.assertEqual(particles_csv(gz, self.path("gz.csv")), want)
        renamed = self.path("plain.h5")
        shutil.copy(CUSTOM, renamed)
        self.assertEqual(particles_csv(renamed, self.path("renamed.csv")), want)

    def test_unwrapped_coordinates_any_column_order(self):
        """xu yu zu several boxes away (image flags), columns shuffled."""
        frames = read_dump(CUSTOM)
        rng = np.random.default_rng(7)
        src = self.path("unwrapped.dump")
        with open(src, "w") as f:
            for fr in frames:
                c, lo, hi = fr["cols"], fr["lo"], fr["hi"]
                n = len(c["id"])
                xu = c["x"] + rng.integers(-3, 4, n) * (hi[0] - lo[0])
                yu = c["y"] + rng.integers(-3, 4, n) * (hi[1] - lo[1])
                f.write("ITEM: TIMESTEP\n%d\nITEM: NUMBER OF ATOMS\n%d\nITEM: BOX BOUNDS pp pp fm\n" % (fr["step"], n))
                for a in range(3):
                    f.write("%r %r\n" % (lo[a], hi[a]))
                f.write("ITEM: ATOMS yu radius zu id xu\n")
                for k in rng.permutation(n):
                    f.write("%r %r %r %d %r\n" % (yu[k], c["radius"][k], c["z"][k], c["id"][k], xu[k]))
        p = analyze(["particles", src, "--length-unit", "m", "-o", self.path("w.csv")])
        self.assertIn("z is shrink-wrapped (boundary fm)", p.stderr)  # and read all the same
        self.assert_same_csv(src, ["--length-unit", "m"], diameter=2 * frames[0]["cols"]["radius"][0])

    def test_reduced_units_in_diameters(self):
        """No unit (LAMMPS units lj): lengths in diameters, as an H5MD file without units."""
        frames = read_dump(CUSTOM)
        src = self.path("lj.dump")
        d = 2 * frames[0]["cols"]["radius"][0]
        with open(src, "w") as f:
            for fr in frames:
                c = fr["cols"]
                f.write("ITEM: TIMESTEP\n%d\nITEM: NUMBER OF ATOMS\n%d\nITEM: BOX BOUNDS pp pp ff\n"
                        % (fr["step"], len(c["id"])))
                for a in range(3):
                    f.write("%r %r\n" % (fr["lo"][a] / d, fr["hi"][a] / d))
                f.write("ITEM: ATOMS id x y z\n")
                for k in range(len(c["id"])):
                    f.write("%d %r %r %r\n" % (c["id"][k], c["x"][k] / d, c["y"][k] / d, c["z"][k] / d))
        self.assert_same_csv(src, ["--diameter", "70um"], ["--diameter", "70um"], unit=None)
        p = analyze(["particles", src, "-q", "-o", self.path("x.csv")])
        self.assertEqual(p.returncode, 1)
        self.assertIn("the dump's lengths have no unit", p.stderr)

    def test_walls_option(self):
        frames = read_dump(CUSTOM)
        lz = frames[0]["hi"][2]
        src = self.path("zperiodic.dump")
        write_lines(src, [line.replace("pp pp ff", "pp pp pp") for line in fixture_lines()])
        p = analyze(["particles", src, "-q", "-o", self.path("x.csv")])
        self.assertEqual(p.returncode, 1)
        self.assertIn("periodic in z", p.stderr)
        self.assertIn("--walls ZLO,ZHI", p.stderr)
        # The walls at the box bounds: the same as reading them from the box.
        got = particles_csv(src, self.path("walls.csv"), "--walls", "0,%r" % lz)
        self.assertEqual(got, particles_csv(CUSTOM, self.path("plain.csv")))

    def test_lmp_run(self):
        """A fresh LAMMPS run of the fixture's input: its three dumps."""
        lmp = shutil.which("lmp")
        if not lmp:
            self.skipTest("no lmp (Debian's lammps; scripts/install-deps WITH_LAMMPS=1)")
        shutil.copy(os.path.join(FIXTURES, "in.granular"), self.dir)
        subprocess.run([lmp, "-in", "in.granular", "-log", "none", "-screen", "none"], cwd=self.dir, check=True,
                       timeout=120, env=dict(os.environ, OMP_NUM_THREADS="1"))
        for dump, args, h5md_args, kw in (
                ("custom.dump", [], [], dict(diameter=7e-5)),
                ("atom.dump", ["--length-unit", "si", "--diameter", "70um"], ["--diameter", "70um"], {}),
                ("unwrapped.dump.gz", [], [], dict(diameter=7e-5))):
            with self.subTest(dump):
                self.assert_same_csv(self.path(dump), args, h5md_args, **kw)


def fixture_lines():
    with open(CUSTOM) as f:
        return f.read().splitlines()


def write_text(path, text):
    with open(path, "w") as f:
        f.write(text)


def write_lines(path, lines):
    write_text(path, "\n".join(lines) + "\n")


def edited(fn):
    """A damage: fn(lines of the custom fixture) -> lines."""
    return lambda path: write_lines(path, fn(fixture_lines()))


def frame_start(lines, k):
    return [i for i, line in enumerate(lines) if line == "ITEM: TIMESTEP"][k]


def set_line(lines, index, text):
    lines[index] = text
    return lines


def atoms_line(lines, k=0):
    return [i for i, line in enumerate(lines) if line.startswith("ITEM: ATOMS")][k]


def gzip_garbage(path):
    with open(path, "wb") as f:
        f.write(b"\x1f\x8b\x08\x00" + bytes(range(256)) * 8)


def gzip_cut(path):
    with open(CUSTOM, "rb") as f:
        data = gzip.compress(f.read())
    with open(path, "wb") as f:
        f.write(data[: len(data) // 2])


def set_field(lines, i, k, value):
    fields = lines[i].split()
    fields[k] = value
    lines[i] = " ".join(fields)
    return lines


def polydisperse(lines):
    return set_field(lines, atoms_line(lines, 1) + 5, 2, "4e-05")


def changing_n(lines):
    s = frame_start(lines, 2)
    lines[s + 3] = "53"
    del lines[-1]
    return lines


def other_ids(lines):
    return set_field(lines, atoms_line(lines, 2) + 1, 1, "99")


def duplicate_id(lines):
    i = atoms_line(lines, 0)
    a, b = lines[i + 1].split(), lines[i + 2].split()
    b[1] = a[1]
    lines[i + 2] = " ".join(b)
    return lines


PARTICLES = ["particles", "{in}", "-q", "--frames", ":", "-o", "{work}/out.csv"]
CASES = [
    ("truncated, one frame left",
     edited(lambda ls: ls[:frame_start(ls, 0) + 9 + 20]), PARTICLES, 1,
     "custom.dump: timestep 0: the file ends (line 33) where atom 21 of 54 should follow: no complete frame"),
    ("truncated last frame (a running run)",
     edited(lambda ls: ls[:frame_start(ls, 2) + 9 + 20]), PARTICLES, 0,
     "timestep 600: the file ends (line 163) where atom 21 of 54 should follow (a running or killed run?); "
     "that last frame skipped"),
    ("last frame ends inside a line (LAMMPS still writing)",
     lambda path: write_text(path, "\n".join(fixture_lines())[:-4]), PARTICLES, 0,
     "timestep 600: the file ends inside line 197 (atom 54 of 54, no newline) (a running or killed run?)"),
    ("a frame short of atoms", edited(lambda ls: ls[:frame_start(ls, 1) - 10] + ls[frame_start(ls, 1) - 2:]),
     PARTICLES, 1, "custom.dump: timestep 0, line 60: the frame holds 46 atom lines, not the 54"),
    ("no id column", edited(lambda ls: [line.replace("ITEM: ATOMS z id", "ITEM: ATOMS z num") for line in ls]),
     PARTICLES, 1,
     "custom.dump: timestep 0, line 13: the ATOMS line has no 'id' column (it has: z num radius x type y)"),
    ("no positions", edited(lambda ls: [line.replace(" x type y", " q type y") for line in ls]), PARTICLES, 1,
     "no complete set of positions (it has: z id radius q type y): it needs x y z, xu yu zu, xs ys zs or xsu"),
    ("non-numeric field", edited(lambda ls: set_line(ls, atoms_line(ls, 1) + 3, "0.1 3 3.5e-05 abc 1 0")),
     PARTICLES, 1, "custom.dump: timestep 300, line 81: field 4 'abc' is not a number"),
    ("a row short of fields", edited(lambda ls: set_line(ls, atoms_line(ls, 2) + 1, "0.1 3 3.5e-05")),
     PARTICLES, 1, "custom.dump: timestep 600, line 144: has 3 fields; the ATOMS line names 6"),
    ("gzip garbage", lambda path: gzip_garbage(path), PARTICLES, 1, "in.dump: gzip-compressed but unreadable"),
    ("gzip stream cut short (a running custom/gz dump)", lambda path: gzip_cut(path), PARTICLES, 0,
     "in.dump: timestep 300: the file ends inside line 106 (atom 28 of 54, no newline) "
     "(the gzip stream is cut short)"),
    ("triclinic box", edited(lambda ls: [
        "ITEM: BOX BOUNDS xy xz yz pp pp ff" if line.startswith("ITEM: BOX") else
        line + (" 1e-05" if line.startswith("0.0000000000000000e+00 2.") else "") for line in ls]),
     PARTICLES, 1, "custom.dump: timestep 0, line 10: the box is triclinic (tilt 1e-05)"),
    ("orthogonal box in triclinic format", edited(lambda ls: [
        "ITEM: BOX BOUNDS xy xz yz pp pp ff" if line.startswith("ITEM: BOX") else
        line + (" 0" if line.startswith("0.0000000000000000e+00 2.") else "") for line in ls]),
     PARTICLES, 0, None),
    ("x not periodic", edited(lambda ls: [line.replace("pp pp ff", "ff pp ff") for line in ls]), PARTICLES, 1,
     "custom.dump: timestep 0, line 9: the box is not periodic in x (boundary ff pp ff)"),
    ("polydisperse", edited(polydisperse), PARTICLES, 1,
     "custom.dump: timestep 300, line 83: particle 5 has radius 4e-05, another 0.000035: polydisperse"),
    ("number of atoms changes", edited(changing_n), PARTICLES, 1,
     "custom.dump: timestep 600, line 138: the number of atoms changes from 54 (first frame) to 53"),
    ("other particles", edited(other_ids), PARTICLES, 1,
     "custom.dump: timestep 600 (frame 2): the particle ids differ from the first frame's"),
    ("duplicate id", edited(duplicate_id), PARTICLES, 1, "timestep 0 (frame 0): particle id 1 appears twice"),
    ("timestep not an integer", edited(lambda ls: set_line(ls, frame_start(ls, 1) + 1, "3e2")), PARTICLES, 1,
     "custom.dump: line 71: the timestep '3e2' is not an integer"),
    ("unknown units style", edited(lambda ls: set_line(ls, 1, "furlongs")), PARTICLES, 1,
     "ITEM: UNITS 'furlongs' is not a LAMMPS units style (lj, real, metal, si"),
    ("not a particle dump", edited(lambda ls: [line.replace("ITEM: NUMBER OF ATOMS", "ITEM: NUMBER OF ENTRIES")
                                               for line in ls]),
     PARTICLES, 1, "custom.dump: timestep 0, line 7: expected 'ITEM: NUMBER OF ATOMS'"),
    ("text that is no dump", lambda path: write_lines(path, ["frame,x", "0,1"]), PARTICLES, 1,
     "not an HDF5 file, nor a LAMMPS text dump"),
    ("--group for a dump", edited(lambda ls: ls), PARTICLES + ["--group", "all"], 1,
     "--group chooses an H5MD particles group; this is a LAMMPS dump"),
    ("walls that leave particles out", edited(lambda ls: ls), PARTICLES + ["--walls", "0,1e-4"], 1,
     "custom.dump: timestep 0 (frame 0): particle id 21 at z = 0.000148 lies outside the walls"),
    ("xdmf of a dump", edited(lambda ls: ls), ["xdmf", "{in}", "-o", "{work}/x.xdmf"], 1,
     "custom.dump: is not HDF5: the XDMF of a trajectory points into its HDF5 datasets. With --particles FILE"),
    ("xdmf --particles of a dump", edited(lambda ls: ls),
     ["xdmf", "{in}", "-q", "--particles", "{work}/fields.h5", "-o", "{work}/fields.xdmf"], 0, None),
    ("classify a dump", edited(lambda ls: ls), ["classify", "{in}", "-q", "--csv", "{work}/row.csv"], 0,
     "no energy series: steady state not checked"),
    ("--walls malformed", edited(lambda ls: ls), PARTICLES + ["--walls", "0"], 2, "--walls: \"0\" is not ZLO,ZHI"),
    ("--length-unit unknown", edited(lambda ls: ls), PARTICLES + ["--length-unit", "furlong"], 1,
     "unit 'furlong' is not supported; use one of m, cm"),
]


class BadDumps(TempDirTest):
    def test_cases(self):
        for k, (name, make, command, code, message) in enumerate(CASES):
            with self.subTest(name):
                work = os.path.join(self.dir, "c%02d" % k)
                os.mkdir(work)
                src = os.path.join(work, "custom.dump" if "gzip" not in name else "in.dump")
                make(src)
                p = analyze([a.format(**{"in": src, "work": work}) for a in command])
                self.assertEqual(p.returncode, code, p.stderr)
                if message:
                    self.assertIn(message, p.stderr)
                if code != 0:
                    self.assertTrue(p.stderr.startswith("error: "), p.stderr)
                    self.assertNotIn("Traceback", p.stderr)


if __name__ == "__main__":
    unittest.main()
