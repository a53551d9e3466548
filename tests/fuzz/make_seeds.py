"""Writes the seed corpora of tests/fuzz (run with Debian's python3, which has
h5py): small valid H5MD files in the forms other programs write, and the
configurations of data/. The seeds are committed; rerun after a format change:
    /usr/bin/python3 tests/fuzz/make_seeds.py"""
import os
import shutil

import h5py
import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
D = 70e-6
POS = np.array([[1, 1, 1], [3, 1, 1], [1, 3, 2], [3, 3, 2.5]]) * D
EDGES = np.array([4, 4, 4]) * D


def h5md(name, kind="fixed", unit="m", scale=1.0, libver="earliest", extra=None):
    def s(v):
        return np.bytes_(v) if kind == "fixed" else v

    path = os.path.join(HERE, "corpus-h5md", name + ".h5md")
    with h5py.File(path, "w", libver=libver) as f:
        f.create_group("h5md").attrs["version"] = np.array([1, 1], dtype="i4")
        box = f.create_group("particles/all/box")
        box.attrs["dimension"] = 3
        box.attrs["boundary"] = (np.array([b"periodic", b"periodic", b"none"]) if kind == "fixed"
                                 else ["periodic", "periodic", "none"])
        box.create_dataset("edges", data=EDGES * scale).attrs["unit"] = s(unit)
        g = f.create_group("particles/all/position")
        g["step"] = np.array([0, 10])
        g.create_dataset("time", data=np.array([0.0, 1e-3])).attrs["unit"] = s("s")
        g.create_dataset("value", data=np.stack([POS, POS * 1.01]) * scale).attrs["unit"] = s(unit)
        if extra:
            extra(f, s)


def walls_and_energies(f, s):
    w = f.create_group("observables/wall_position")
    w["step"] = np.array([0, 10])
    w.create_dataset("value", data=np.array([[0, 4 * D], [0.1 * D, 4.1 * D]])).attrs["unit"] = s("m")
    for name in ("kinetic_energy", "elastic_energy"):
        e = f.create_group("observables/" + name)
        e["step"] = np.arange(0, 11, 5)
        e["time"] = np.arange(3) * 5e-4
        e["value"] = np.array([1.0, 2.0, 3.0])
    p = f.create_group("parameters/particles")
    p.attrs["diameter"] = D
    f["parameters/config"] = "[box]\nlx = 4\n"


def velocities(f, s):
    g = f.create_group("particles/all/velocity")
    g["step"] = np.array([0, 10])
    g.create_dataset("value", data=np.ones((2, 4, 3))).attrs["unit"] = s("nm ps-1")


def moving_box(f, s):
    del f["particles/all/box/edges"]
    g = f.create_group("particles/all/box/edges")
    g["step"] = np.array([0, 10])
    g.create_dataset("value", data=np.stack([EDGES, EDGES * [1.1, 1, 1]])).attrs["unit"] = s("m")


def fixed_interval_axes(f, s):
    g = f["particles/all/position"]
    del g["step"], g["time"]
    g["step"] = 10
    g["step"].attrs["offset"] = 0
    g["time"] = 1e-3


def chunked_gzip(f, s):
    v = f["particles/all/position/value"]
    data, unit = v[()], v.attrs["unit"]
    del f["particles/all/position/value"]
    d = f.create_dataset("particles/all/position/value", data=data, chunks=(1, 4, 3), compression="gzip",
                         maxshape=(None, 4, 3), fillvalue=np.nan)
    d.attrs["unit"] = unit


def main():
    for sub in ("corpus-h5md", "corpus-config"):
        shutil.rmtree(os.path.join(HERE, sub), ignore_errors=True)
        os.makedirs(os.path.join(HERE, sub))
    h5md("plain")
    h5md("vl-utf8-nm", kind="vl", unit="nm", scale=1e9)
    h5md("walls-energies", extra=walls_and_energies)
    h5md("velocities-vl", kind="vl", extra=velocities)
    h5md("moving-box-vl", kind="vl", extra=moving_box)
    h5md("fixed-interval", extra=fixed_interval_axes)
    h5md("chunked-gzip", extra=chunked_gzip)
    # Checksummed metadata (superblock 3): corrupt headers fail the checksum
    # in libhdf5, so mutations reach the reader through the data.
    h5md("latest-walls", libver="latest", extra=walls_and_energies)
    h5md("latest-vl-um", kind="vl", unit="um", scale=1e6, libver="latest", extra=velocities)
    data = os.path.join(HERE, "..", "..", "data")
    for name in ("thesis.toml", "demo.toml"):
        shutil.copy(os.path.join(data, name), os.path.join(HERE, "corpus-config", name))
    for name in sorted(os.listdir(os.path.join(data, "bad-configs"))):
        shutil.copy(os.path.join(data, "bad-configs", name), os.path.join(HERE, "corpus-config", "bad-" + name))


if __name__ == "__main__":
    main()
