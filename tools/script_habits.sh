# SPDX-License-Identifier: MIT
# Sourced by the shell tools (tools/demo, test, setup, sanitize) first thing: --help prints the
# script's header comment (its usage) and exits 0, --version the project's version; any other
# argument that starts with - is refused with exit 2, but those a script names in SCRIPT_OPTIONS
# (space-separated) before sourcing. Usage: . script_habits.sh "$0" "$@"
script_habits() {
  local script=$1 name
  name=$(basename "$script")
  shift
  for a in "$@"; do
    case $a in
      -h|--help)
        sed -n '2,/^[^#]/{/^#/!q;s/^# \{0,1\}//;/SPDX/d;p}' "$script"
        exit 0 ;;
      --version)
        echo "$name $(sed -n 's/^project(iwsim VERSION \([0-9.]*\).*/\1/p' "$(dirname "$script")/../CMakeLists.txt")"
        exit 0 ;;
      -*)
        case " ${SCRIPT_OPTIONS:-} " in *" $a "*) continue ;; esac
        echo "$name: unknown option '$a' (try --help)" >&2
        exit 2 ;;
    esac
  done
}
script_habits "$@"
