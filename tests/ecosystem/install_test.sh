#!/usr/bin/env bash
# The installed tree on its own (README, "Installed use"):
#   install_test.sh BUILD_DIR WORK_DIR
# cmake --install into a temporary prefix; the programs, man pages (when
# help2man was found), bash completion, workflow and sweep files are there;
# the installed sweep runs a 1 x 1 grid with the installed programs (the
# source tree and build directory out of sight), and its completion file
# completes the subcommands. Exits 77 (skipped) without snakemake or
# Debian's matplotlib.
set -euo pipefail
build=$(realpath "$1")
work=$(realpath -m "$2")
command -v snakemake >/dev/null || { echo "snakemake missing: skipped"; exit 77; }
/usr/bin/python3 -c "import matplotlib, h5py, numpy" 2>/dev/null || { echo "matplotlib/h5py missing: skipped"; exit 77; }
fail() { echo "FAIL: $*" >&2; exit 1; }

rm -rf "$work"
mkdir -p "$work"
prefix="$work/prefix"
cmake --install "$build" --prefix "$prefix" >"$work/install.log" || { cat "$work/install.log"; fail "cmake --install"; }
share="$prefix/share/granvdw"
for f in bin/granvdw-sim bin/granvdw-analyze share/granvdw/scripts/sweep share/granvdw/workflow/Snakefile \
         share/granvdw/workflow/profiles/slurm-executor/config.yaml share/granvdw/sweeps/tiny.toml \
         share/granvdw/demo.toml share/bash-completion/completions/granvdw-sim \
         share/bash-completion/completions/granvdw-analyze share/doc/granvdw/model.md \
         share/doc/granvdw/phases.md share/doc/granvdw/README.md share/doc/granvdw/LICENSE; do
  [[ -e "$prefix/$f" ]] || fail "not installed: $f"
done
# What needs a source tree stays out: the build, test, lint and benchmark scripts, the validation records.
for f in scripts/demo scripts/test scripts/lint scripts/bench-sim scripts/install-deps validation; do
  [[ ! -e "$share/$f" ]] || fail "installed, though it needs a source tree: $f"
done
if grep -q "^HELP2MAN:FILEPATH=/" "$build/CMakeCache.txt"; then
  for tool in granvdw-sim granvdw-analyze; do
    grep -q "^\.SH NAME" "$prefix/share/man/man1/$tool.1" || fail "no man page for $tool"
  done
  # The subcommands' options are in granvdw-analyze's page.
  for option in "\-\-series" "\-\-particles" "\-\-boundary"; do
    grep -q -- "$option" "$prefix/share/man/man1/granvdw-analyze.1" || fail "man page without $option"
  done
fi

# One point, from the installed demo configuration.
cat >"$work/one.toml" <<TOML
name = "one"
base = "$share/demo.toml"
[grid]
amplitude = [0.5]
filling_fraction = [0.10]
[runs]
"box.lx" = 20.0
"box.ly" = 10.0
"box.lz" = 8.0
"run.steps" = 2000
"output.snapshot_every" = 500
"output.thermo_every" = 50
"output.checkpoint_every" = 0
[classify]
last = 3
TOML
# Run from elsewhere, with the build directory and the source tree nowhere
# on PATH: the sweep must find PREFIX/bin by itself.
(cd "$work" && env PATH=/usr/bin:/bin "$share/scripts/sweep" one.toml -o out -j 2 -- -p >"$work/sweep.log" 2>&1) ||
  { cat "$work/sweep.log"; fail "the installed sweep"; }
table="$work/out/phase_diagram.csv"
[[ $(tail -n +2 "$table" | grep -c .) == 1 ]] || { cat "$work/sweep.log"; fail "expected 1 row in $table"; }
[[ -s "$work/out/phase_diagram.png" ]] || fail "no phase-diagram picture"
grep -q -- "--sim $prefix/bin/granvdw-sim" "$work/sweep.log" || fail "the sweep did not run $prefix/bin/granvdw-sim"
grep -q "$prefix/bin/granvdw-analyze table" "$work/sweep.log" || fail "the sweep did not run $prefix/bin/granvdw-analyze"
[[ -s "$work/out/runs/A0.5_fil0.1_s1_random.xdmf" ]] || fail "no XDMF beside the trajectory"

# Dry run: lists the jobs, runs nothing.
(cd "$work" && env PATH=/usr/bin:/bin "$share/scripts/sweep" one.toml -o dry --dry-run >"$work/dry.log" 2>&1) ||
  { cat "$work/dry.log"; fail "sweep --dry-run"; }
grep -q "simulate" "$work/dry.log" || fail "the dry run lists no simulate job"
[[ ! -e "$work/dry/runs" ]] || fail "the dry run ran something"

# Completion from the installed file, against the installed programs.
touch "$work/o.h5"  # table takes runs as well as tables
got=$(PATH="$prefix/bin:/usr/bin:/bin" bash -c '
  shopt -s extglob
  source "$1/share/bash-completion/completions/granvdw-analyze"
  COMP_WORDS=(granvdw-analyze x); COMP_CWORD=1; _granvdw_analyze; echo "${COMPREPLY[*]}"
  COMP_WORDS=(granvdw-analyze xdmf --par); COMP_CWORD=2; _granvdw_analyze; echo "${COMPREPLY[*]}"
  COMP_WORDS=(granvdw-sim --res); COMP_CWORD=1; _granvdw_sim; echo "${COMPREPLY[*]}"
  COMP_WORDS=(granvdw-analyze classify --ser); COMP_CWORD=2; _granvdw_analyze; echo "${COMPREPLY[*]}"
  cd "$2" && COMP_WORDS=(granvdw-analyze table o); COMP_CWORD=2; _granvdw_analyze; echo "${COMPREPLY[*]}"' \
  _ "$prefix" "$work")
[[ $got == $'xyz xdmf\n--particles\n--resume\n--series\no.h5 out' ]] || fail "completion gave: $got"
echo "installed tree: all passed"
