#!/usr/bin/python3
"""Checks that LAMMPS, set up as in in.granvdw, runs granvdw's model before it is timed.

1. Head-on pair collision, no vdW: restitution (target eps, docs/model.md 2.1),
   over impacts at several phases of the time grid.
2. Normal impact on a resting wall: wall restitution (target eps_w).
3. The vdW table as LAMMPS evaluates it (pair_write): well depth = integral
   of the force from contact to the cut-off (target U0), energy at contact.
4. Two spheres released at rest at 0.99 of the vdW range (vdW table only):
   kinetic energy on reaching contact against the exact potential drop.
5. Drive phase: a sphere at rest on the bottom wall at t = 0 is hit by the
   wall moving up at A w (the wall of in.granvdw starts in phase with
   granvdw's A sin(w t)).

Usage: validate.py CONFIG.toml [--set section.key=value ...] [--lmp lmp]
Exit status 1 if a check is off by more than its tolerance.
"""
import argparse
import math
import os
import re
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from make_table import write_table  # noqa: E402
from model import Model, restitution_from_dashpot  # noqa: E402

NTABLE = 20001


def lammps(lmp, workdir, script):
    path = os.path.join(workdir, "in.check")
    with open(path, "w") as f:
        f.write(script)
    out = subprocess.run([lmp, "-in", path, "-log", "none", "-echo", "none"], cwd=workdir,
                         capture_output=True, text=True)
    if out.returncode != 0:
        raise SystemExit(f"lammps failed:\n{out.stdout[-3000:]}\n{out.stderr[-2000:]}")
    return dict(re.findall(r"^RESULT (\S+) (\S+)$", out.stdout, re.M))


def header(m, zlo, zhi, pair):
    box = 20 * m.d
    return f"""units si
atom_style sphere
boundary p p f
atom_modify map array
comm_modify vel yes
region box block 0 {box} 0 {box} {zlo} {zhi}
create_box 1 box
{pair}
neighbor {m.skin} bin
neigh_modify delay 0 every 1 check yes
timestep {m.dt}
"""


def sphere(i, x, y, z, m):
    return f"create_atoms 1 single {x} {y} {z}\nset atom {i} diameter {m.d} density {m.density}\n"


def pair_restitution(m, lmp, wd, phase):
    """Spheres approach at 0.01 m/s each; phase shifts first contact on the time grid."""
    v = 0.01
    gap = 2 * v * m.dt * (20 + phase)
    c = 10 * m.d
    s = header(m, 0, 20 * m.d, f"pair_style gran/hooke {m.k} NULL {m.lammps_gamma_pair()} NULL 0.0 0\n"
               "pair_coeff * *")
    s += sphere(1, c - 0.5 * (m.d + gap), c, c, m) + sphere(2, c + 0.5 * (m.d + gap), c, c, m)
    s += f"velocity all set 0 0 0\nset atom 1 vx {v}\nset atom 2 vx {-v}\nfix 1 all nve/sphere\n"
    s += f"thermo 0\nrun {int(round(2.5 * math.pi * math.sqrt(m.m / 2 / m.k) / m.dt))}\n"
    s += "variable e equal (vx[2]-vx[1])/(2*" + str(v) + ")\nprint \"RESULT eps ${e}\"\n"
    return float(lammps(lmp, wd, s)["eps"])


def wall_restitution(m, lmp, wd, phase):
    v = 0.01
    z0 = 0.5 * m.d + v * m.dt * (20 + phase)
    s = header(m, -m.d, 20 * m.d, f"pair_style gran/hooke {m.k} NULL {m.lammps_gamma_pair()} NULL 0.0 0\n"
               "pair_coeff * *")
    s += sphere(1, 10 * m.d, 10 * m.d, z0, m)
    s += f"fix w all wall/gran hooke {m.k} NULL {m.lammps_gamma_wall()} NULL 0.0 0 zplane 0 NULL\n"
    s += f"velocity all set 0 0 {-v}\nfix 1 all nve/sphere\nthermo 0\n"
    s += f"run {int(round(2.5 * math.pi * math.sqrt(m.m / m.k) / m.dt))}\n"
    s += f"variable e equal vz[1]/{v}\nprint \"RESULT eps ${{e}}\"\n"
    return float(lammps(lmp, wd, s)["eps"])


def table_well(m, lmp, wd):
    """Integrates LAMMPS's own interpolated force (pair_write) from contact to the cut-off."""
    table = os.path.join(wd, "vdw.table")
    write_table(m, table, NTABLE, 0.8)
    points = 200001
    s = header(m, 0, 20 * m.d, f"pair_style table linear {NTABLE}\npair_coeff 1 1 {table} VDW {m.r_cut}")
    s += sphere(1, m.d, m.d, m.d, m)
    s += f"pair_write 1 1 {points} r {m.d} {m.r_cut} written.table VDW\n"
    lammps(lmp, wd, s)
    r, e, f = [], [], []
    with open(os.path.join(wd, "written.table")) as fh:
        for line in fh:
            p = line.split()
            if len(p) == 4 and p[0].isdigit():
                r.append(float(p[1]))
                e.append(float(p[2]))
                f.append(float(p[3]))
    well = -sum(0.5 * (f[i] + f[i + 1]) * (r[i + 1] - r[i]) for i in range(len(r) - 1))
    worst = max(abs(-fi - m.vdw_force(ri - m.d)) / m.vdw_force(ri - m.d) for ri, fi in zip(r[1:-1], f[1:-1]))
    return well, -e[0], worst


def release_from_rest(m, lmp, wd):
    table = os.path.join(wd, "vdw.table")
    h_start = 0.99 * m.h_cut
    c = 10 * m.d
    # vdW alone: the dashpot would already brake in the half kick of the step that first overlaps.
    s = header(m, 0, 20 * m.d, f"pair_style table linear {NTABLE}\npair_coeff 1 1 {table} VDW {m.r_cut}")
    s += sphere(1, c - 0.5 * (m.d + h_start), c, c, m) + sphere(2, c + 0.5 * (m.d + h_start), c, c, m)
    s += "velocity all set 0 0 0\nfix 1 all nve/sphere\n"
    s += f"variable h equal x[2]-x[1]-{m.d}\nfix stop all halt 1 v_h < 0.0 error continue\n"
    s += "thermo 0\nrun 10000000\n"
    s += f"variable k equal 0.5*{m.m}*(vx[1]^2+vx[2]^2)\n"
    s += 'print "RESULT ke ${k}"\nprint "RESULT h ${h}"\n'
    res = lammps(lmp, wd, s)
    h_end = float(res["h"])
    return float(res["ke"]), m.vdw_energy(h_start) - m.vdw_energy(h_end)


def drive_phase(m, lmp, wd):
    s = header(m, -m.amplitude - m.d, m.L + m.amplitude + m.d,
               f"pair_style gran/hooke {m.k} NULL {m.lammps_gamma_pair()} NULL 0.0 0\npair_coeff * *")
    s += sphere(1, 10 * m.d, 10 * m.d, 0.5 * m.d, m) + "velocity all set 0 0 0\n"
    s += (f"reset_timestep 0\nfix w all wall/gran hooke {m.k} NULL {m.lammps_gamma_wall()} NULL 0.0 0 "
          f"zplane {-m.amplitude} {m.L - m.amplitude} wiggle z {m.amplitude} {m.period}\n")
    s += f"reset_timestep {round(0.25 * m.period / m.dt)}\nfix 1 all nve/sphere\nthermo 0\n"
    s += f"run {int(round(1.5 * math.pi * math.sqrt(m.m / m.k) / m.dt))}\n"
    s += 'variable v equal vz[1]\nprint "RESULT vz ${v}"\n'
    return float(lammps(lmp, wd, s)["vz"])


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("config")
    ap.add_argument("--set", action="append", default=[], metavar="section.key=value")
    ap.add_argument("--lmp", default="lmp")
    args = ap.parse_args()
    m = Model(args.config, args.set)
    eps_w = restitution_from_dashpot(m.mu_wall, m.m, m.k)
    ok = True

    def check(name, got, want, tol):
        nonlocal ok
        good = abs(got - want) <= tol * abs(want)
        ok &= good
        print(f"  {name:48s} {got:.6g}  (target {want:.6g}, tolerance {tol:.1%}) {'ok' if good else 'FAIL'}")

    with tempfile.TemporaryDirectory() as wd:
        print("LAMMPS model checks (bench/lammps/validate.py)")
        phases = [i / 8 for i in range(8)]
        e = [pair_restitution(m, args.lmp, wd, p) for p in phases]
        print(f"  pair restitution over 8 impact phases: {min(e):.5f} .. {max(e):.5f}")
        check("pair restitution, mean", sum(e) / len(e), m.eps, 0.003)
        ew = [wall_restitution(m, args.lmp, wd, p) for p in phases]
        print(f"  wall restitution over 8 impact phases: {min(ew):.5f} .. {max(ew):.5f}")
        check("wall restitution, mean", sum(ew) / len(ew), eps_w, 0.003)
        well, e0, worst = table_well(m, args.lmp, wd)
        print(f"  table force, worst relative error on (d, d + h_cut): {worst:.2e}")
        check("U0 = integral of the table force [J]", well, m.U0, 0.001)
        check("-energy at contact [J]", e0, m.U0, 0.001)
        ke, drop = release_from_rest(m, args.lmp, wd)
        check("kinetic energy at contact, from 0.99 h_cut [J]", ke, drop, 0.001)
        vz = drive_phase(m, args.lmp, wd)
        check("drive: speed of a sphere hit at rest [m/s]", vz,
              (1 + eps_w) * m.amplitude * 2 * math.pi / m.period, 0.02)
    sys.exit(0 if ok else 1)


if __name__ == "__main__":
    main()
