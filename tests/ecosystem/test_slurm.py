"""SLURM support (README, "SLURM"): the cluster profile's status script
against stand-ins for sacct and squeue, and the profile for Snakemake's own
--slurm executor taking account, partition and per-rule resources from the
sweep file, through stand-ins for sbatch, sacct and sacctmgr that run the
jobs here."""
import os
import shutil
import stat
import subprocess
import sys
import unittest

SOURCE = os.environ["GRANVDW_SOURCE_DIR"]
BUILD = os.environ["GRANVDW_BINARY_DIR"]
STATUS = os.path.join(SOURCE, "workflow", "profiles", "slurm", "status.py")
sys.path.insert(0, os.path.join(SOURCE, "tests"))
from tempdir import TempDirTest  # noqa: E402


def script(path, text):
    with open(path, "w") as f:
        f.write("#!/usr/bin/env bash\n" + text)
    os.chmod(path, os.stat(path).st_mode | stat.S_IXUSR)


class Dir(TempDirTest):
    def setUp(self):
        super().setUp()
        self.fake = os.path.join(self.dir, "fake")
        os.mkdir(self.fake)


class StatusScript(Dir):
    """A job id is success only when SLURM says COMPLETED."""

    def fake_slurm(self, sacct=None, squeue=None):
        """sacct/squeue stand-ins answering `sacct`/`squeue` (None: not there)."""
        for name in ("sacct", "squeue"):
            path = os.path.join(self.fake, name)
            if os.path.exists(path):
                os.remove(path)
        if sacct is not None:
            script(os.path.join(self.fake, "sacct"), sacct)
        if squeue is not None:
            script(os.path.join(self.fake, "squeue"), squeue)

    def status(self, job="4242", grace="300"):
        # PATH without the real SLURM tools, if the machine has them.
        env = dict(os.environ, PATH=self.fake + ":/usr/bin:/bin", GRANVDW_SLURM_GRACE=grace)
        p = subprocess.run(["/usr/bin/python3", STATUS, job], capture_output=True, text=True, cwd=self.dir, env=env)
        self.assertEqual(p.returncode, 0, p.stderr)
        return p.stdout.strip()

    def test_states_sacct_knows(self):
        for state, verdict in (("COMPLETED", "success"), ("RUNNING", "running"), ("PENDING", "running"),
                               ("COMPLETING", "running"), ("FAILED", "failed"), ("TIMEOUT", "failed"),
                               ("CANCELLED+", "failed"), ("OUT_OF_MEMORY", "failed"), ("NODE_FAIL", "failed")):
            with self.subTest(state=state):
                self.fake_slurm(sacct=f'[[ $2 == 4242 ]] && echo "{state}"\n', squeue="exit 1\n")
                self.assertEqual(self.status(), verdict)

    def test_squeue_when_sacct_is_silent(self):
        self.fake_slurm(sacct="exit 0\n", squeue='echo RUNNING\n')
        self.assertEqual(self.status(), "running")
        self.fake_slurm(sacct="echo 'sacct: error: Slurm accounting storage is disabled' >&2; exit 1\n",
                        squeue='echo PENDING\n')
        self.assertEqual(self.status(), "running")

    def test_unknown_job_is_never_a_success(self):
        # squeue's answer to an id it does not know.
        unknown = "echo 'slurm_load_jobs error: Invalid job id specified' >&2; exit 1\n"
        for sacct, squeue in (("exit 0\n", unknown), (None, None), ("sleep 0; exit 1\n", unknown)):
            with self.subTest(sacct=sacct, squeue=squeue):
                shutil.rmtree(os.path.join(self.dir, ".snakemake"), ignore_errors=True)
                self.fake_slurm(sacct=sacct, squeue=squeue)
                # Within the grace period (sacct lags behind sbatch): running ...
                self.assertEqual(self.status(grace="300"), "running")
                self.assertEqual(self.status(grace="300"), "running")
                # ... after it: failed, never success.
                self.assertEqual(self.status(grace="0"), "failed")
                # Another id has its own grace period.
                self.assertEqual(self.status(job="4243", grace="300"), "running")


@unittest.skipUnless(shutil.which("snakemake"), "snakemake missing")
class SlurmExecutorProfile(Dir):
    def test_sbatch_gets_the_sweep_files_account_partition_and_resources(self):
        sweep = os.path.join(self.dir, "one.toml")
        with open(sweep, "w") as f:
            f.write(f'''name = "one"
base = "{SOURCE}/data/demo.toml"
[grid]
amplitude = [0.5]
filling_fraction = [0.10]
[runs]
"box.lx" = 20.0
"box.ly" = 10.0
"box.lz" = 8.0
"run.steps" = 1000
"output.snapshot_every" = 500
"output.thermo_every" = 50
"output.checkpoint_every" = 0
[classify]
last = 2
runtime = 7
mem_mb = 700
[simulate]
threads = 1
runtime = 11
mem_mb = 500
partition = "long"
[slurm]
account = "granular"
partition = "short"
''')
        log = os.path.join(self.dir, "sbatch.log")
        # sbatch: records its command line, runs --wrap in -D in the background.
        script(os.path.join(self.fake, "sbatch"), f'''
echo "$*" >>{log}
out=/dev/null dir=. wrap=""
while (($#)); do
  case $1 in -o) out=$2; shift ;; -D) dir=$2; shift ;; --wrap=*) wrap=${{1#--wrap=}} ;; esac
  shift
done
id=$$$RANDOM
out=${{out//%j/$id}}
mkdir -p "$(dirname "$dir/$out")"
( cd "$dir" && bash -c "$wrap" >"$out" 2>&1; echo $? >"{self.fake}/job.$id" ) &
echo "Submitted batch job $id"
''')
        script(os.path.join(self.fake, "sacct"), f'''
for a; do [[ $prev == -j ]] && id=$a; prev=$a; done
f="{self.fake}/job.$id"
if [[ -f $f ]]; then [[ $(cat "$f") == 0 ]] && echo "$id|COMPLETED" || echo "$id|FAILED"; else echo "$id|RUNNING"; fi
''')
        script(os.path.join(self.fake, "sacctmgr"), "echo granular other\n")
        # srun -n1 --cpu-bind=q CMD..., as the job step runs its rule.
        script(os.path.join(self.fake, "srun"), 'while [[ $1 == -* ]]; do shift; done; exec "$@"\n')
        out = os.path.join(self.dir, "out")
        # CI=true: Snakemake checks the jobs every second, not every ten.
        env = dict(os.environ, PATH=self.fake + ":" + os.environ["PATH"], USER=os.environ.get("USER", "me"), CI="true")
        p = subprocess.run(["snakemake", "-s", os.path.join(SOURCE, "workflow", "Snakefile"), "--directory", out,
                            "--config", f"sweep={sweep}", f"bin={BUILD}", "--profile",
                            os.path.join(SOURCE, "workflow", "profiles", "slurm-executor"), "-j", "2"],
                           capture_output=True, text=True, env=env, timeout=240)
        if p.returncode != 0:
            top = os.path.join(out, ".snakemake", "slurm_logs")
            logs = [os.path.join(r, n) for r, _, ns in os.walk(top) for n in ns]
            self.fail(p.stdout[-3000:] + p.stderr[-3000:] + "".join(open(f).read()[-2000:] for f in logs))
        self.assertTrue(os.path.exists(os.path.join(out, "phase_diagram.csv")))
        with open(log) as f:
            calls = f.read().splitlines()
        simulate = [c for c in calls if "-J" in c and "simulate" in c.split("--wrap")[0]]
        classify = [c for c in calls if "-J" in c and "classify" in c.split("--wrap")[0]]
        self.assertEqual((len(simulate), len(classify)), (1, 1), calls)
        for call, part, runtime, mem in ((simulate[0], "long", 11, 500), (classify[0], "short", 7, 700)):
            head = call.split("--wrap")[0].split()
            self.assertIn(f"-A granular -p {part} -t {runtime} --mem {mem} --cpus-per-task=1", " ".join(head))
        # The table and the picture ran locally.
        self.assertEqual(len(calls), 2, calls)


if __name__ == "__main__":
    unittest.main()
