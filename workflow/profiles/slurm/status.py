#!/usr/bin/python3
"""Snakemake cluster-status for SLURM: prints running, success or failed for
a job id, from sacct, else squeue. A job neither knows (no accounting, or
long gone) is reported as success, which leaves the verdict to Snakemake's
own check of the job's output files. A job that SLURM ended at its time
limit counts as failed; its simulation has checkpointed and the next
invocation resumes it."""
import subprocess
import sys

RUNNING = {"PENDING", "CONFIGURING", "COMPLETING", "RUNNING", "SUSPENDED", "REQUEUED", "RESIZING"}


def ask(cmd):
    try:
        return subprocess.run(cmd, capture_output=True, text=True, timeout=30).stdout.split()
    except (OSError, subprocess.TimeoutExpired):
        return []


def main():
    job = sys.argv[1]
    states = ask(["sacct", "-j", job, "-X", "-n", "-P", "-o", "State"]) or ask(["squeue", "-j", job, "-h", "-o", "%T"])
    if not states:
        print("success")
        return
    state = states[0].rstrip("+")
    print("running" if state in RUNNING else "success" if state == "COMPLETED" else "failed")


if __name__ == "__main__":
    main()
