# Defaults of workflow/Snakefile; override any with --config key=value.
sweep: ""                # the sweep file (required; absolute, or relative to --directory)
bin: ""                  # build directory holding sim/granvdw-sim and analysis/cli/granvdw-analyze
                         # (default: the repository's build/)
python: /usr/bin/python3 # Debian's, with matplotlib, h5py and numpy
retry_failed: true       # points that failed last time are rerun
