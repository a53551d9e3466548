# Snakemake profile for a SLURM cluster through sbatch (Snakemake 7 --cluster;
# workflow/profiles/slurm-executor uses Snakemake's own --slurm instead):
#   scripts/sweep data/sweeps/NAME.toml --slurm
#   snakemake -s workflow/Snakefile --profile workflow/profiles/slurm --directory OUT --config sweep=... bin=...
# Every simulate job is one sbatch job with the threads, memory (mem_mb) and
# wall time (runtime, minutes) of the sweep's [simulate] table; classify
# jobs are submitted with the defaults below, the table and plots run locally. Set the partition and account for
# your site in SBATCH_PARTITION / SBATCH_ACCOUNT (sbatch reads them), or edit
# the sbatch line. The build directory and the output directory must be on
# a file system the compute nodes share.
cluster: >-
  mkdir -p logs/slurm &&
  sbatch --parsable
  --job-name=granvdw-{rule}-{wildcards}
  --cpus-per-task={threads}
  --mem={resources.mem_mb}
  --time={resources.runtime}
  --output=logs/slurm/{rule}-{wildcards}-%j.out
cluster-status: status.py   # in this folder
cluster-cancel: scancel
default-resources:
  - runtime=30
  - mem_mb=2000
jobs: 200
max-jobs-per-second: 5
max-status-checks-per-second: 2
local-cores: 1
latency-wait: 60
keep-going: true
rerun-incomplete: true
printshellcmds: true
