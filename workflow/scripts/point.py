#!/usr/bin/python3
"""One sweep point, as the Snakefile runs it: simulate, then classify.

An anneal run starts from the nearest higher-A run of its line that was
classified homogeneous (and steady, unless --require-steady no), thesis
3.4.2; the start chosen, and the A/d of a swap run's start, go to
RUN.start for the classification (the swap test of the table).

A point that fails for a reason of its own (the simulator or the classifier
rejects it) does not fail its Snakemake job: it records the failure in its
status file and gets a row labelled "failed", so that the other points and
the table go on. An interrupted simulation (a signal, e.g. SLURM's time
limit) does fail the job: the simulator has checkpointed, and the next
invocation resumes it.
"""
import argparse
import csv
import json
import os
import subprocess
import sys


def last_line(path):
    try:
        with open(path, errors="replace") as f:
            lines = [line.strip() for line in f if line.strip()]
        return lines[-1] if lines else ""
    except OSError:
        return ""


def write_status(path, text):
    with open(path + ".tmp", "w") as f:
        f.write(text + "\n")
    os.replace(path + ".tmp", path)


def status_of(path):
    with open(path) as f:
        return f.read().strip()


def run_simulator(a, mode):
    cmd = [a.sim, a.base, "-o", a.out, "-q", "--threads", str(a.threads), mode]
    for s in a.set:
        cmd += ["--set", s]
    with open(a.log, "a") as log:
        log.write("$ " + " ".join(cmd) + "\n")
        log.flush()
        return subprocess.call(cmd, stdout=log, stderr=subprocess.STDOUT)


def homogeneous_start(candidates, require_steady):
    """The first candidate NAME=A whose classification (points/NAME.json) is
    a homogeneous state: (name, A, None), or (None, None, why not)."""
    seen = []
    for c in candidates:
        name, amplitude = c.split("=", 1)
        try:
            with open(os.path.join("points", name + ".json")) as f:
                report = json.load(f)
        except (OSError, ValueError) as e:
            seen.append("%s: no classification (%s)" % (name, e))
            continue
        label = report.get("label", "")
        steady = report.get("steady", {})
        if not label.startswith("homogeneous"):
            seen.append("%s: %s" % (name, label))
        elif require_steady and not (steady.get("checked") and steady.get("steady")):
            seen.append("%s: %s, not steady" % (name, label))
        else:
            return name, amplitude, None
    return None, None, "; ".join(seen)


def simulate(a):
    os.makedirs(os.path.dirname(a.out) or ".", exist_ok=True)
    os.makedirs(os.path.dirname(a.log) or ".", exist_ok=True)
    start = os.path.splitext(a.out)[0] + ".start"
    if a.source_status and status_of(a.source_status) != "ok":
        write_status(a.status, "failed: its start point failed (%s)" % a.source_status)
        return 0
    if a.start_candidates:
        name, amplitude, why = homogeneous_start(a.start_candidates, a.require_steady == "yes")
        if name is None:
            write_status(a.status, "failed: no verified homogeneous start at a higher A (%s)" % why)
            return 0
        a.set += ["init.mode=file", "init.from=runs/%s.h5" % name, "init.frame=-1"]
        a.start_amplitude = amplitude
    if a.start_amplitude:
        with open(start, "w") as f:
            f.write(str(a.start_amplitude) + "\n")
    # An existing run with a checkpoint continues (to a raised run.steps, or
    # after an interruption); one whose other settings the sweep changed
    # since starts over.
    resume = os.path.exists(a.out) and os.path.exists(a.out + ".ckpt")
    rc = run_simulator(a, "--resume" if resume else "--force")
    if resume and rc == 1 and "differs from the checkpointed run" in last_line(a.log):
        rc = run_simulator(a, "--force")
    if rc == 0:
        write_status(a.status, "ok")
        return 0
    if rc >= 128 or rc < 0:
        print("simulation interrupted (exit %d); rerun the workflow to resume it" % rc, file=sys.stderr)
        return rc if rc > 0 else 128 - rc
    write_status(a.status, "failed: simulator exit %d: %s" % (rc, last_line(a.log)))
    return 0


def failed_row(a, reason):
    meta = dict(kv.split("=", 1) for kv in a.meta)
    columns = ["path", "A_d", "phi", "eps", "hamaker", "g", "seed", "protocol", "label", "warnings"]
    row = dict(meta, path=a.run, protocol=a.protocol, label="failed", warnings=reason)
    with open(a.csv, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=columns, extrasaction="ignore")
        w.writeheader()
        w.writerow({c: row.get(c, "") for c in columns})
    with open(a.json, "w") as f:
        json.dump({"file": a.run, "label": "failed", "protocol": a.protocol, "reason": reason}, f, indent=2)
        f.write("\n")


def classify(a):
    os.makedirs(os.path.dirname(a.csv) or ".", exist_ok=True)
    status = status_of(a.status)
    if status != "ok":
        failed_row(a, status)
        return 0
    cmd = [a.analyze, "classify", a.run, "--csv", a.csv, "--json", "-o", a.json, "--protocol", a.protocol]
    if a.start_file and os.path.exists(a.start_file):
        with open(a.start_file) as f:
            cmd += ["--start-amplitude", f.read().strip()]
    cmd += a.args
    with open(a.log, "w") as log:
        log.write("$ " + " ".join(cmd) + "\n")
        log.flush()
        rc = subprocess.call(cmd, stdout=log, stderr=subprocess.STDOUT)
    if rc != 0:
        failed_row(a, "classification failed: " + last_line(a.log))
    return 0


def main():
    p = argparse.ArgumentParser(description=__doc__)
    sub = p.add_subparsers(dest="command", required=True)
    s = sub.add_parser("simulate")
    for name in ("--sim", "--base", "--out", "--status", "--log"):
        s.add_argument(name, required=True)
    s.add_argument("--threads", type=int, default=1)
    s.add_argument("--source-status", default="")
    s.add_argument("--start-amplitude", default="", help="A/d of the run that starts this one")
    s.add_argument("--start-candidates", nargs="*", default=[],
                   help="NAME=A runs that may start this one, nearest first; the first homogeneous one does")
    s.add_argument("--require-steady", choices=("yes", "no"), default="yes")
    s.add_argument("--set", nargs="*", default=[])
    c = sub.add_parser("classify")
    for name in ("--analyze", "--status", "--run", "--csv", "--json", "--log", "--protocol"):
        c.add_argument(name, required=True)
    c.add_argument("--meta", nargs="*", default=[], help="NAME=VALUE columns of a failed row")
    c.add_argument("--start-file", default="", help="RUN.start written by simulate")
    c.add_argument("--args", nargs=argparse.REMAINDER, default=[], help="extra classify arguments")
    a = p.parse_args()
    return simulate(a) if a.command == "simulate" else classify(a)


if __name__ == "__main__":
    sys.exit(main())
