"""Corpus of H5MD files as other programs write them (h5py: variable-length
UTF-8 strings, other units, time-dependent boxes, compression filters) and of
output paths, run through granvdw-analyze (run by CTest with Debian's python3;
the executables come in GRANVDW_ANALYZE and GRANVDW_SIM).

Each CASES row: name, how to damage the base file, the command, the expected
exit code and a substring of the message. Then positive tests: the same
crystal in other units and string kinds gives the same per-particle values
as the metre original."""
import hashlib
import os
import subprocess
import sys
import unittest

import h5py
import numpy as np

sys.path.insert(0, os.path.join(os.environ["GRANVDW_SOURCE_DIR"], "tests", "cli"))
from simtest import TempDirTest, sim  # noqa: E402

ANALYZE = os.environ["GRANVDW_ANALYZE"]
D = 70e-6


def fcc_block(cells, d):
    a = d * np.sqrt(2)
    basis = np.array([[0, 0, 0], [0.5, 0.5, 0], [0.5, 0, 0.5], [0, 0.5, 0.5]])
    grid = np.stack(np.meshgrid(*[np.arange(c) for c in cells], indexing="ij"), -1).reshape(-1, 1, 3)
    return ((grid + basis).reshape(-1, 3) * a), np.array(cells) * a


POS, SPAN = fcc_block((3, 3, 4), D)
POS[:, 2] += D
EDGES = np.array([SPAN[0], SPAN[1], POS[:, 2].max() + D])


def text(value, kind):
    """A string attribute value as h5py stores it: 'fixed' ASCII or 'vl' UTF-8."""
    if kind == "fixed":
        return np.bytes_(value) if isinstance(value, str) else np.array([np.bytes_(v) for v in value])
    return value


def write_base(path, unit="m", scale=1.0, kind="fixed", boundary=("periodic", "periodic", "none"),
               edge_unit=None, positions=None):
    """Two frames (steps 0 and 10) of the crystal between the box faces."""
    pos = POS if positions is None else positions
    with h5py.File(path, "w") as f:
        f.create_group("h5md").attrs["version"] = np.array([1, 1], dtype="i4")
        box = f.create_group("particles/all/box")
        box.attrs["dimension"] = 3
        box.attrs["boundary"] = text(list(boundary), kind)
        e = box.create_dataset("edges", data=EDGES * scale)
        g = f.create_group("particles/all/position")
        g.create_dataset("step", data=np.array([0, 10], dtype="i8"))
        t = g.create_dataset("time", data=np.array([0.0, 1e-3]))
        t.attrs["unit"] = text("s", kind)
        v = g.create_dataset("value", data=np.stack([pos, pos]) * scale)
        if unit is not None:
            v.attrs["unit"] = text(unit, kind)
            e.attrs["unit"] = text(edge_unit or unit, kind)


def replace(f, name, data, **kw):
    attrs = dict(f[name].attrs) if name in f else {}
    if name in f:
        del f[name]
    d = f.create_dataset(name, data=data, **kw)
    for k, v in attrs.items():
        d.attrs[k] = v
    return d


def series(f, name, value, steps=None):
    g = f.create_group("observables/" + name)
    g["step"] = np.arange(len(value)) if steps is None else steps
    g["time"] = np.arange(len(value)) * 1e-4
    g["value"] = value


def edit(fn):
    """A damage: fn(f) on the base file opened r+."""
    def make(path, work):
        write_base(path)
        with h5py.File(path, "r+") as f:
            fn(f)
    return make


def base(**kw):
    return lambda path, work: write_base(path, **kw)


def not_hdf5(path, work):
    with open(path, "w") as f:
        f.write("frame,x\n0,1\n")


def corrupt_superblock(path, work):
    """Checksummed metadata (libver latest) with a broken base address, as
    fuzz_h5md_raw found: the SWMR retry of the open slept for minutes."""
    with h5py.File(path, "w", libver="latest") as f:
        f["particles/all/position/value"] = np.zeros((1, 2, 3))
    with open(path, "r+b") as f:
        f.seek(16)
        f.write(b"\xfe" + b"\xff" * 11)


def classify_csv(path, work):
    """The base file and, beside it, its one-row phase table."""
    write_base(path)
    subprocess.run([ANALYZE, "classify", path, "--diameter", "70um", "-q", "--csv", work("row.csv")],
                   check=True, capture_output=True)


def dir_link(path, work):
    write_base(path)
    os.symlink(path, work("link.h5"))


PARTICLES = ["particles", "{in}", "--diameter", "70um", "-q", "-o", "{work}/out.csv"]
OBSERVABLES = ["observables", "{in}", "--diameter", "70um", "-q", "-o", "{work}/out.h5"]
CLASSIFY = ["classify", "{in}", "--diameter", "70um", "-q", "--csv", "{work}/row.csv"]
VL_DIFF_UNIT = "unit 'furlong' of /particles/all/position/value is not supported; use one of m, cm, mm, um"

# name, make(path, work), command, exit code, message substring (None: no check)
CASES = [
    # units
    ("length unit unknown", base(unit="furlong"), PARTICLES, 1, VL_DIFF_UNIT),
    ("length unit unknown (h5py VL UTF-8)", base(unit="furlong", kind="vl"), PARTICLES, 1, VL_DIFF_UNIT),
    ("length unit is a velocity", base(unit="m s-1"), PARTICLES, 1,
     "unit 'm s-1' of /particles/all/position/value is not supported"),
    ("edge unit unknown", base(edge_unit="parsec"), PARTICLES, 1,
     "unit 'parsec' of /particles/all/box/edges is not supported"),
    ("velocity unit is a length",
     edit(lambda f: f.create_dataset("particles/all/velocity/value", data=np.zeros((2, len(POS), 3)))
          .attrs.create("unit", "m")),
     PARTICLES, 1, "unit 'm' of /particles/all/velocity/value is not supported; use one of a length over a time"),
    ("time unit unknown", edit(lambda f: f["particles/all/position/time"].attrs.create("unit", "fortnight")),
     PARTICLES, 1, "unit 'fortnight' of /particles/all/position/time is not supported; use one of s, ms"),
    ("no unit without --diameter", base(unit=None), ["particles", "{in}", "-q", "-o", "{work}/out.csv"], 1,
     "has no unit (reduced units)"),
    ("unit attribute not a string", edit(lambda f: f["particles/all/position/value"].attrs.create("unit", 3)),
     PARTICLES, 1, "/particles/all/position/value: attribute 'unit' is not a string"),
    ("unit attribute of two strings",
     edit(lambda f: f["particles/all/position/value"].attrs.create(
         "unit", np.array(["m", "nm"], dtype=h5py.string_dtype()))),
     PARTICLES, 1, "attribute 'unit' holds 2 strings, expected one"),
    # box
    ("periodic z", base(boundary=("periodic",) * 3), PARTICLES, 1, "periodic in z: the slab analysis needs walls"),
    ("periodic z (h5py VL UTF-8)", base(boundary=("periodic",) * 3, kind="vl"), PARTICLES, 1, "periodic in z"),
    ("x not periodic", base(boundary=("none", "periodic", "none")), PARTICLES, 1, "x and y must be periodic"),
    ("boundary value unknown", base(boundary=("periodic", "periodic", "open")), PARTICLES, 1,
     "boundary 'open' is neither 'periodic' nor 'none'"),
    ("boundary of two directions", base(boundary=("periodic", "periodic")), PARTICLES, 1,
     "boundary must name 3 directions"),
    ("two-dimensional box", edit(lambda f: f["particles/all/box"].attrs.create("dimension", 2)), PARTICLES, 1,
     "only three-dimensional boxes"),
    ("triclinic box", edit(lambda f: replace(f, "particles/all/box/edges",
                                             np.diag(EDGES) + np.array([[0, 1e-5, 0], [0, 0, 0], [0, 0, 0]]))),
     PARTICLES, 1, "triclinic box"),
    ("edges of the wrong shape", edit(lambda f: replace(f, "particles/all/box/edges", EDGES[:2])), PARTICLES, 1,
     "/particles/all/box/edges must have shape [3] (or [3, 3]); it has [2]"),
    ("negative edge", edit(lambda f: replace(f, "particles/all/box/edges", EDGES * [1, -1, 1])), PARTICLES, 1,
     "edges must be positive"),
    ("time-dependent edges start after the frames",
     edit(lambda f: (f.__delitem__("particles/all/box/edges"),
                     f.create_dataset("particles/all/box/edges/step", data=[5, 10]),
                     f.create_dataset("particles/all/box/edges/value", data=np.stack([EDGES, EDGES])))),
     ["particles", "{in}", "--diameter", "70um", "-q", "--frames", "0", "-o", "{work}/out.csv"], 1,
     "/particles/all/box/edges: no row for step 0 (frame 0)"),
    ("time-dependent edges without steps",
     edit(lambda f: (f.__delitem__("particles/all/box/edges"),
                     f.create_dataset("particles/all/box/edges/value", data=np.stack([EDGES, EDGES])))),
     PARTICLES, 1, "/particles/all/box/edges: missing step dataset"),
    # datasets
    ("compressed with a filter HDF5 lacks (lzf)",
     edit(lambda f: replace(f, "particles/all/position/value", np.stack([POS, POS]), compression="lzf")),
     PARTICLES, 1, "is compressed with HDF5 filter 32000"),
    ("positions of rank 2", edit(lambda f: replace(f, "particles/all/position/value", POS)), PARTICLES, 1,
     "/particles/all/position/value must have shape [frames, N, 3]; it has [%d, 3]" % len(POS)),
    ("positions of width 4", edit(lambda f: replace(f, "particles/all/position/value", np.zeros((2, 5, 4)))),
     PARTICLES, 1, "it has [2, 5, 4]"),
    ("no particles", edit(lambda f: replace(f, "particles/all/position/value", np.zeros((2, 0, 3)))), PARTICLES,
     1, "holds no particles"),
    ("positions as strings",
     edit(lambda f: replace(f, "particles/all/position/value", np.array([b"x"] * 6).reshape(1, 2, 3))),
     PARTICLES, 1, "is not a numeric dataset"),
    ("step missing", edit(lambda f: f.__delitem__("particles/all/position/step")), PARTICLES, 1,
     "missing step dataset"),
    ("fixed-interval steps overflow (UB found by fuzz_h5md_reader)",
     edit(lambda f: (f.__delitem__("particles/all/position/step"),
                     f.create_dataset("particles/all/position/step", data=np.int64(9 * 10**18))
                     .attrs.create("offset", 9e18))),
     PARTICLES, 1, "/particles/all/position/step: fixed interval"),
    ("step of rank 2", edit(lambda f: replace(f, "particles/all/position/step", np.zeros((2, 2), "i8"))),
     PARTICLES, 1, "/particles/all/position/step: must be one-dimensional; has shape [2, 2]"),
    ("scalar velocity (crashed)", edit(lambda f: f.create_dataset("particles/all/velocity/value", data=1.0)),
     PARTICLES, 0, "velocities ignored"),
    ("observable of width 0 (crashed)", edit(lambda f: series(f, "kinetic_energy", np.zeros((10, 0)))),
     OBSERVABLES, 1, "/observables/kinetic_energy/value has no columns (shape [10, 0])"),
    ("observable of rank 3", edit(lambda f: series(f, "kinetic_energy", np.zeros((10, 1, 1)))), OBSERVABLES, 1,
     "/observables/kinetic_energy/value must have shape [rows] or [rows, width]"),
    ("energy parts of unequal widths (heap overflow)",
     edit(lambda f: (series(f, "elastic_energy", np.zeros(10)), series(f, "vdw_energy", np.zeros((10, 2))))),
     CLASSIFY, 1, "/observables/vdw_energy: must have one column, not 2"),
    ("energy series longer than its steps",
     edit(lambda f: series(f, "kinetic_energy", np.ones(40), steps=np.arange(0, 30))), CLASSIFY, 0, None),
    ("walls of the wrong shape", edit(lambda f: series(f, "wall_position", np.zeros((2, 3)))), PARTICLES, 1,
     "/observables/wall_position/value must have shape [frames, 2]; it has [2, 3]"),
    ("wall steps not increasing",
     edit(lambda f: series(f, "wall_position", np.tile([0, EDGES[2]], (2, 1)), steps=[10, 0])), PARTICLES, 1,
     "/observables/wall_position/step: steps must increase"),
    ("not an HDF5 file", not_hdf5, PARTICLES, 1, "not an HDF5 file, nor a LAMMPS text dump"),
    # particles groups, walls given
    ("several particles groups", edit(lambda f: f.create_group("particles/other")), PARTICLES, 1,
     "in.h5: has several particles groups (all, other): choose one with --group"),
    ("--group of two", edit(lambda f: f.create_group("particles/other")), PARTICLES + ["--group", "all"], 0, None),
    ("--group unknown", base(), PARTICLES + ["--group", "water"], 1,
     "in.h5: no particles group 'water' (--group); the file has: all"),
    ("no particles group", edit(lambda f: f.__delitem__("particles")), PARTICLES, 1,
     "in.h5: no /particles group: not an H5MD trajectory"),
    ("periodic z with --walls", base(boundary=("periodic",) * 3), PARTICLES + ["--walls", "0,%r" % EDGES[2]], 0,
     None),
    ("--walls replace wall_position",
     edit(lambda f: series(f, "wall_position", np.tile([0, EDGES[2]], (2, 1)), steps=[0, 10])),
     PARTICLES + ["--walls", "0,%r" % EDGES[2]], 0, "the walls given (--walls) replace /observables/wall_position"),
    ("--walls leave particles out", base(), PARTICLES + ["--walls", "0,%r" % (EDGES[2] / 2)], 1,
     "lies outside the walls"),
    ("--length-unit for H5MD", base(), PARTICLES + ["--length-unit", "m"], 1, "--length-unit is for LAMMPS dumps"),
    ("corrupt superblock (hung)", corrupt_superblock, PARTICLES, 1,
     "cannot open HDF5 file: incorrect metadata checksum"),
    ("no such file", lambda path, work: None, PARTICLES, 1, "no such file"),
    # output paths
    ("particles -o the input", base(), ["particles", "{in}", "--diameter", "70um", "-q", "-o", "{in}"], 1,
     "is the input"),
    ("xyz -o the input", base(), ["xyz", "{in}", "--diameter", "70um", "-q", "-o", "{in}"], 1, "is the input"),
    ("observables -o the input", base(), ["observables", "{in}", "--diameter", "70um", "-q", "-o", "{in}"], 1,
     "refusing to overwrite it"),
    ("observables -o the input spelt otherwise", base(),
     ["observables", "{in}", "--diameter", "70um", "-q", "-o", "{work}/../{workname}/in.h5"], 1, "is the input"),
    ("particles -o a link to the input", dir_link,
     ["particles", "{in}", "--diameter", "70um", "-q", "-o", "{work}/link.h5"], 1, "is the input"),
    ("classify --csv the input", base(), ["classify", "{in}", "--diameter", "70um", "-q", "--csv", "{in}"], 1,
     "is the input"),
    ("classify -o the input", base(), ["classify", "{in}", "--diameter", "70um", "-o", "{in}"], 1,
     "is the input"),
    ("table -o its CSV input", classify_csv, ["table", "{work}/row.csv", "-o", "{work}/row.csv"], 1,
     "is the input"),
    ("table --markdown its H5MD input", base(),
     ["table", "{in}", "--diameter", "70um", "-o", "{work}/t.csv", "--markdown", "{in}"], 1, "is the input"),
    ("output into a missing directory", base(),
     ["particles", "{in}", "--diameter", "70um", "-q", "-o", "{work}/no/such/dir/out.csv"], 1,
     "cannot create: no directory"),
    ("HDF5 output into a missing directory", base(),
     ["observables", "{in}", "--diameter", "70um", "-q", "-o", "{work}/missing/out.h5"], 1,
     "cannot create: no directory"),
    ("output is a directory", base(), ["particles", "{in}", "--diameter", "70um", "-q", "-o", "{work}"], 1,
     "it is a directory"),
]


def digest(path):
    with open(path, "rb") as f:
        return hashlib.sha256(f.read()).hexdigest()


def analyze(args, **kw):
    return subprocess.run([ANALYZE] + [str(a) for a in args], capture_output=True, text=True, timeout=60, **kw)


class Corpus(TempDirTest):
    def test_cases(self):
        self.assertGreaterEqual(len(CASES), 25)
        for name, make, command, code, message in CASES:
            with self.subTest(name):
                work = os.path.join(self.dir, "c%02d" % CASES.index((name, make, command, code, message)))
                os.mkdir(work)
                src = os.path.join(work, "in.h5")
                make(src, lambda n: os.path.join(work, n))
                before = {n: digest(os.path.join(work, n)) for n in os.listdir(work)
                          if os.path.isfile(os.path.join(work, n))}
                args = [a.format(**{"in": src, "work": work, "workname": os.path.basename(work)}) for a in command]
                p = analyze(args)
                self.assertEqual(p.returncode, code, p.stderr)
                if message:
                    self.assertIn(message, p.stderr)
                if code != 0:
                    self.assertNotIn("Traceback", p.stderr)
                    self.assertTrue(p.stderr.startswith("error: "), p.stderr)
                # No input is touched and no temporary file is left behind.
                for n, h in before.items():
                    self.assertEqual(digest(os.path.join(work, n)), h, n)
                self.assertEqual([n for n in os.listdir(work) if ".tmp-" in n], [])


class LockedFile(TempDirTest):
    def test_a_file_open_for_writing_is_named_locked(self):
        src = self.path("run.h5")
        write_base(src)
        with h5py.File(src, "a"):  # as granvdw-sim holds its trajectory
            p = analyze(PARTICLES[:1] + [src] + PARTICLES[2:-1] + [self.path("p.csv")])
            self.assertEqual(p.returncode, 1)
            for part in (src, "is locked", "granvdw-sim", "HDF5_USE_FILE_LOCKING=FALSE"):
                self.assertIn(part, p.stderr)
            env = dict(os.environ, HDF5_USE_FILE_LOCKING="FALSE")
            p = analyze(PARTICLES[:1] + [src] + PARTICLES[2:-1] + [self.path("p.csv")], env=env)
            self.assertEqual(p.returncode, 0, p.stderr)


class OutputsAreReplacedWhole(TempDirTest):
    def test_a_failed_analysis_keeps_the_previous_output(self):
        src, out = self.path("run.h5"), self.path("p.csv")
        write_base(src)
        for command in (["particles", src, "--frames", ":"], ["xyz", src, "--frames", ":"],
                        ["observables", src, "--frames", ":"]):
            with open(out, "w") as f:
                f.write("the previous good output\n")
            with h5py.File(src, "r+") as f:  # frame 1 breaks after frame 0 is written
                f["particles/all/position/value"][1, 3, 2] = 10 * EDGES[2]
            p = analyze(command + ["--diameter", "70um", "-q", "-o", out])
            self.assertEqual(p.returncode, 1, command)
            self.assertIn("frame 1", p.stderr)
            with open(out) as f:
                self.assertEqual(f.read(), "the previous good output\n", command)
            self.assertEqual([n for n in os.listdir(self.dir) if ".tmp-" in n], [])
            write_base(src)

    def test_a_good_run_replaces_it_with_the_file_mode_of_a_new_file(self):
        src, out = self.path("run.h5"), self.path("p.csv")
        write_base(src)
        with open(out, "w") as f:
            f.write("old\n")
        old = os.umask(0o022)
        try:
            p = analyze(["particles", src, "--diameter", "70um", "-q", "-o", out])
        finally:
            os.umask(old)
        self.assertEqual(p.returncode, 0, p.stderr)
        with open(out) as f:
            self.assertTrue(f.readline().startswith("frame,id,"))
        self.assertEqual(os.stat(out).st_mode & 0o777, 0o644)


def particles(src, *extra):
    out = src + ".csv"
    p = analyze(["particles", src, "-q", "-o", out] + list(extra))
    if p.returncode != 0:
        raise AssertionError(p.stderr)
    return np.genfromtxt(out, delimiter=",", names=True)


class SameResultsInOtherUnits(TempDirTest):
    """The crystal in metres with fixed-length ASCII strings is the reference."""

    def assert_same(self, got, ref):
        self.assertEqual(got.dtype.names, ref.dtype.names)
        for c in ref.dtype.names:
            if c in ("frame", "id", "Z", "xi", "solid", "cluster"):
                np.testing.assert_array_equal(got[c], ref[c], c)
            else:
                np.testing.assert_allclose(got[c], ref[c], rtol=1e-9, atol=1e-15, err_msg=c)

    def test_units_and_string_kinds(self):
        ref_path = self.path("m.h5")
        write_base(ref_path)
        ref = particles(ref_path, "--diameter", "70um")
        self.assertEqual(len(ref), len(POS))
        variants = {
            "nm": dict(unit="nm", scale=1e9),
            "nm_vl": dict(unit="nm", scale=1e9, kind="vl"),
            "um_vl_micro_sign": dict(unit="\u00b5m", scale=1e6, kind="vl"),
            "angstrom_vl": dict(unit="\u00c5", scale=1e10, kind="vl"),
            "A_fixed": dict(unit="A", scale=1e10),
            "mm_vl_edges_in_cm": dict(unit="mm", scale=1e3, kind="vl"),
            "m_vl": dict(unit="m", kind="vl"),
        }
        for name, kw in variants.items():
            with self.subTest(name):
                src = self.path(name + ".h5")
                write_base(src, **kw)
                if name == "mm_vl_edges_in_cm":
                    with h5py.File(src, "r+") as f:
                        e = f["particles/all/box/edges"]
                        e[...] = EDGES * 100
                        e.attrs["unit"] = "cm"
                self.assert_same(particles(src, "--diameter", "70um"), ref)

    def test_reduced_units_with_the_diameter(self):
        ref_path = self.path("m.h5")
        write_base(ref_path)
        ref = particles(ref_path, "--diameter", "70um")
        src = self.path("lj.h5")
        write_base(src, unit=None, scale=1 / D)  # lengths in diameters, no unit at all
        self.assert_same(particles(src, "--diameter", "70um"), ref)
        write_base(src, unit="1", scale=1 / D, kind="vl")  # the dimensionless unit of H5MD
        self.assert_same(particles(src, "--diameter", "70e-6"), ref)

    def test_time_dependent_box(self):
        src = self.path("npt.h5")
        write_base(src)
        grown = EDGES * [1.25, 1.5, 1]
        with h5py.File(src, "r+") as f:
            del f["particles/all/box/edges"]
            g = f.create_group("particles/all/box/edges")
            g["step"] = np.array([0, 10])
            g["time"] = np.array([0.0, 1e-3])
            g.create_dataset("value", data=np.stack([EDGES, grown]) * 1e6).attrs["unit"] = "um"
        out = self.path("npt.xyz")
        p = analyze(["xyz", src, "--diameter", "70um", "--frames", ":", "-q", "-o", out])
        self.assertEqual(p.returncode, 0, p.stderr)
        with open(out) as f:
            heads = [line for line in f if line.startswith("Lattice")]
        lattices = [np.array(h.split('"')[1].split(), float).reshape(3, 3).diagonal() for h in heads]
        np.testing.assert_allclose(lattices[0], EDGES, rtol=1e-12)
        np.testing.assert_allclose(lattices[1][:2], grown[:2], rtol=1e-12)
        # A frame between two box rows takes the last box set before it.
        with h5py.File(src, "r+") as f:
            f["particles/all/box/edges/step"][1] = 5
        p = analyze(["xyz", src, "--diameter", "70um", "-q", "-o", out])
        self.assertEqual(p.returncode, 0, p.stderr)
        with open(out) as f:
            head = [line for line in f if line.startswith("Lattice")][0]
        np.testing.assert_allclose(np.array(head.split('"')[1].split(), float)[0], grown[0], rtol=1e-12)

    def test_velocities_in_other_units_reach_the_simulator(self):
        # granvdw-sim starts from a file's velocities through the same reader.
        rng = np.random.default_rng(3)
        grid = np.stack(np.meshgrid(np.arange(5), np.arange(4), np.arange(4), indexing="ij"), -1).reshape(-1, 3)
        pos = (grid * 2.0 + 1.0) * D
        vel = rng.normal(0, 0.01, grid.shape)  # m/s
        units = (("mm s-1", 1e3), ("nm/ps", 1e-3), ("um ms^-1", 1e3), ("Angstrom fs-1", 1e-5))
        for k, (unit, factor) in enumerate(units):
            with self.subTest(unit):
                src = self.path("v.h5")
                with h5py.File(src, "w") as f:
                    box = f.create_group("particles/all/box")
                    box.attrs["boundary"] = ["periodic", "periodic", "none"]
                    box.create_dataset("edges", data=np.array([12, 10, 10]) * D * 1e9).attrs["unit"] = "nm"
                    for name, data, u in (("position", pos * 1e9, "nm"), ("velocity", vel * factor, unit)):
                        g = f.create_group("particles/all/" + name)
                        g["step"] = np.array([0])
                        g.create_dataset("value", data=data[None]).attrs["unit"] = u
                out = self.path("run-%d.h5" % k)
                sim(["-o", out], ["init.mode=file", f"init.from={src}", "run.steps=0",
                                  "output.snapshot_every=1", "drive.amplitude=0"])
                with h5py.File(out, "r") as f:
                    np.testing.assert_allclose(f["particles/all/position/value"][0], pos, rtol=1e-6)
                    np.testing.assert_allclose(f["particles/all/velocity/value"][0], vel, rtol=1e-5, atol=1e-9)


if __name__ == "__main__":
    unittest.main()
