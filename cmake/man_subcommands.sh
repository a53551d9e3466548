#!/usr/bin/env bash
# help2man --include text with every subcommand's --help, so that the man page
# of a program with subcommands lists their options too:
#   cmake/man_subcommands.sh PROGRAM OUT SUBCOMMAND...
set -euo pipefail
program=$1 out=$2
shift 2
{
  echo "[SUBCOMMANDS]"
  for sub in "$@"; do
    echo ".SS $sub"
    echo ".nf"
    # roff: a leading dot or quote would start a request; backslashes escape.
    "$program" "$sub" --help | sed -e 's/\\/\\e/g' -e 's/^\([.'"'"']\)/\\\&\1/'
    echo ".fi"
  done
} >"$out"
