# Bash completion for granvdw-sim and granvdw-analyze (installed as
# share/bash-completion/completions/granvdw-sim and granvdw-analyze). The
# subcommands and options are read from the programs' own --help at
# completion time, so they never fall out of step with them.

_granvdw_help_options() {  # PROGRAM [SUBCOMMAND]: the options its --help lists
  "$@" --help 2>/dev/null | grep -oE '(^|[ ,])--?[A-Za-z][-A-Za-z0-9]*' | tr -d ' ,' | sort -u
}

_granvdw_files() {  # PATTERN: matching files, and directories to descend into
  compopt -o filenames 2>/dev/null
  COMPREPLY=($(compgen -f -X "!$1" -- "$cur") $(compgen -d -- "$cur"))
}

_granvdw_sim() {
  local cur=${COMP_WORDS[COMP_CWORD]} prev=${COMP_WORDS[COMP_CWORD - 1]}
  case $prev in
    -o | --output) _granvdw_files '*.h5'; return ;;
    --set | --threads) return ;;
  esac
  if [[ $cur == -* ]]; then
    COMPREPLY=($(compgen -W "$(_granvdw_help_options "${COMP_WORDS[0]}")" -- "$cur"))
  else
    _granvdw_files '*.toml'
  fi
}

_granvdw_analyze() {
  local cur=${COMP_WORDS[COMP_CWORD]} prev=${COMP_WORDS[COMP_CWORD - 1]} sub="" w
  for w in "${COMP_WORDS[@]:1:COMP_CWORD-1}"; do
    [[ $w != -* ]] && { sub=$w; break; }
  done
  if [[ -z $sub ]]; then
    local subs
    subs=$("${COMP_WORDS[0]}" --help 2>/dev/null | awk '/^Subcommands:/ {on = 1; next} on && NF {print $1}')
    COMPREPLY=($(compgen -W "$subs --help --version" -- "$cur"))
    return
  fi
  case $prev in
    -o | --output | --particles | --markdown | --boundary) _granvdw_files '*.*'; return ;;
    --thresholds) _granvdw_files '*.toml'; return ;;
    --csv)  # observables: a directory of tables; classify: a one-row table
      if [[ $sub == observables ]]; then
        compopt -o filenames 2>/dev/null; COMPREPLY=($(compgen -d -- "$cur"))
      else
        _granvdw_files '*.csv'
      fi
      return ;;
    --frames | --diameter | --group | --walls | --length-unit | --rc | --dc | --xi-min | --threads | --bins | \
      --rdf-max | --rdf-bins | --x-bin | --z-bin | --from | --until | --series | --from-step | --spacing | \
      --spacing-time | --last | --min-frames | --threshold | --protocol | --start-amplitude) return ;;
  esac
  if [[ $cur == -* ]]; then
    COMPREPLY=($(compgen -W "$(_granvdw_help_options "${COMP_WORDS[0]}" "$sub")" -- "$cur"))
  elif [[ $sub == table ]]; then
    _granvdw_files '*.@(h5|h5md|dump|lammpstrj|atom|gz|csv)'  # runs, or tables to merge
  elif [[ $sub == predict ]]; then
    _granvdw_files '*.toml'
  else
    _granvdw_files '*.@(h5|h5md|dump|lammpstrj|atom|gz)'  # H5MD or a LAMMPS dump
  fi
}

complete -F _granvdw_sim granvdw-sim
complete -F _granvdw_analyze granvdw-analyze
