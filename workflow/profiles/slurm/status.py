#!/usr/bin/python3
"""Snakemake cluster-status for SLURM: prints running, success or failed for
a job id, from sacct, else squeue.

Only a job SLURM reports COMPLETED is a success. A job neither command knows
is reported running for a grace period (GRANVDW_SLURM_GRACE seconds, default
300: sacct can lag behind sbatch, and a slurmctld restart or a timeout is
transient), and failed after it: a job SLURM forgot, or an id that never was,
must not pass for done, since Snakemake would then take whatever partial
outputs it left. The first time a job went unanswered is kept in
.snakemake/granvdw-slurm-status/ID. A job SLURM ended at its time limit
counts as failed; its simulation has checkpointed and the next invocation
resumes it."""
import os
import subprocess
import sys
import time
from pathlib import Path

RUNNING = {"PENDING", "CONFIGURING", "COMPLETING", "RUNNING", "SUSPENDED", "REQUEUED", "RESIZING",
           "REQUEUE_HOLD", "REQUEUE_FED", "SIGNALING", "STAGE_OUT", "STOPPED", "RESV_DEL_HOLD"}
STATE_DIR = Path(".snakemake") / "granvdw-slurm-status"


def ask(cmd):
    """The words of the command's answer; [] when it has none or fails."""
    try:
        p = subprocess.run(cmd, capture_output=True, text=True, timeout=30)
    except (OSError, subprocess.TimeoutExpired):
        return []
    return p.stdout.split() if p.returncode == 0 else []


def unanswered(job):
    """running within the grace period since the job first went unanswered, else failed."""
    grace = float(os.environ.get("GRANVDW_SLURM_GRACE", "300"))
    mark = STATE_DIR / job
    try:
        STATE_DIR.mkdir(parents=True, exist_ok=True)
        if not mark.exists():
            mark.write_text(str(time.time()))
        first = float(mark.read_text())
    except (OSError, ValueError):
        return "failed"
    return "running" if time.time() - first < grace else "failed"


def verdict(state):
    state = state.rstrip("+")  # "CANCELLED+" when cancelled by a user
    if state in RUNNING:
        return "running"
    return "success" if state == "COMPLETED" else "failed"


def main():
    if len(sys.argv) != 2 or not sys.argv[1].strip():
        print("usage: status.py JOBID", file=sys.stderr)
        sys.exit(2)
    job = sys.argv[1].strip().split(";")[0]  # sbatch --parsable: "ID" or "ID;cluster"
    states = ask(["sacct", "-j", job, "-X", "-n", "-P", "-o", "State"])
    if not states:
        states = ask(["squeue", "-j", job, "-h", "-o", "%T"])
    print(verdict(states[0]) if states else unanswered(job))


if __name__ == "__main__":
    main()
