# Snakemake profile for Snakemake's own SLURM executor (snakemake --slurm,
# Snakemake 7.19 and later; Debian 12 has 7.21):
#   scripts/sweep data/sweeps/NAME.toml --slurm-executor
#   snakemake -s workflow/Snakefile --profile workflow/profiles/slurm-executor --directory OUT \
#       --config sweep=... bin=...
# Every simulate and classify job is one sbatch job: -A and -p from the
# sweep file's [slurm] table (account, partition; [simulate] partition for
# the runs alone), -t and --mem from its [simulate] and [classify] tables
# (runtime in minutes, mem_mb), --cpus-per-task from [simulate] threads. The
# table and the plots run locally. Without [slurm] account, Snakemake asks
# sacct for the user's default account. SLURM's own logs go to
# OUT/.snakemake/slurm_logs/. The build (or installed) directory and the
# output directory must be on a file system the compute nodes share.
slurm: true
jobs: 200
max-jobs-per-second: 5
max-status-checks-per-second: 1
local-cores: 1
latency-wait: 60
keep-going: true
rerun-incomplete: true
printshellcmds: true
