#!/usr/bin/python3
"""Energy time series of a run (docs/model.md section 5).

    scripts/plot_energy.py RUN.h5 [--classify classify.json] -o energy

Top: kinetic, potential (elastic + vdW + gravity) and total energy; bottom:
the work done by the walls and the energy dissipated, both cumulative. With
the JSON report of `granvdw-analyze classify` the start of the steady part
(dashed) and the frames it pooled (shaded) are marked. Writes PREFIX.png and
PREFIX.pdf.
"""
import plot_common  # noqa: F401  (first: it names the Python that lacks h5py or matplotlib)
import argparse
import json

from plot_common import open_trajectory, plain_axis, plt, save, si_scale


def series(f, name):
    g = f.get("observables/" + name)
    return (g["time"][()], g["value"][()]) if g is not None else None


def common_rows(s):
    """The rows every series has: a running (or killed) run writes a row's
    values before its time, one observable after another."""
    n = min((len(v[0]) for v in s.values() if v is not None), default=0)
    return {k: (v[0][:n], v[1][:n]) if v is not None else None for k, v in s.items()}


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("run", help="H5MD trajectory of granvdw-sim")
    p.add_argument("--classify", help="JSON report of granvdw-analyze classify")
    p.add_argument("-o", "--output", default="energy", help="prefix of the PNG and PDF")
    a = p.parse_args()

    with open_trajectory(a.run) as f:
        names = ("kinetic_energy", "elastic_energy", "vdw_energy", "gravity_energy", "total_energy", "wall_work",
                 "dissipated_energy")
        s = {n: series(f, n) for n in names}
        dt = float(f["parameters/run"].attrs["dt"])
    s = common_rows(s)
    if s["kinetic_energy"] is None:
        raise SystemExit("%s: no /observables/kinetic_energy" % a.run)
    t = s["kinetic_energy"][0]
    potential = sum(s[n][1] for n in ("elastic_energy", "vdw_energy", "gravity_energy") if s[n] is not None)

    top_series = [s["kinetic_energy"][1], potential] + ([s["total_energy"][1]] if s["total_energy"] else [])
    k_top, unit_top = si_scale(top_series, "J")
    k_bottom, unit_bottom = si_scale([s[n][1] for n in ("wall_work", "dissipated_energy") if s[n] is not None], "J")

    fig, (top, bottom) = plt.subplots(2, 1, figsize=(7, 6), sharex=True, constrained_layout=True)
    top.plot(t, s["kinetic_energy"][1] * k_top, lw=0.8, label="kinetic")
    top.plot(t, potential * k_top, lw=0.8, label="potential (elastic + vdW)")
    if s["total_energy"] is not None:
        top.plot(s["total_energy"][0], s["total_energy"][1] * k_top, lw=0.8, label="total")
    top.set_ylabel("energy (%s)" % unit_top)
    top.legend(fontsize=8)
    for n, label in (("wall_work", "work by the walls"), ("dissipated_energy", "dissipated")):
        if s[n] is not None:
            bottom.plot(s[n][0], s[n][1] * k_bottom, lw=0.8, label=label)
    bottom.set_ylabel("cumulative (%s)" % unit_bottom)
    bottom.set_xlabel("time (s)")
    bottom.legend(fontsize=8)
    for ax in (top, bottom):
        plain_axis(ax.yaxis)

    if a.classify:
        with open(a.classify) as f:
            report = json.load(f)
        title = report.get("label", "")
        steady = report.get("steady", {})
        frames = report.get("frame_steps", [])
        for ax in (top, bottom):
            if steady.get("checked"):
                ax.axvline(steady["start_step"] * dt, color="grey", ls="--", lw=0.8)
            if frames:
                ax.axvspan(frames[0] * dt, frames[-1] * dt, color="grey", alpha=0.15)
        if steady.get("checked"):
            title += (", steady from step %d" if steady["steady"] else ", not steady (transient cut at step %d)") \
                % steady["start_step"]
        top.set_title(title)
    for path in save(fig, a.output):
        print(path)


if __name__ == "__main__":
    main()
