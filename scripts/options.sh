# Sourced by the scripts in scripts/: their command-line options, --help, and the checks of
# what they need, written once.
#
#   source "$(dirname "${BASH_SOURCE[0]}")/options.sh"
#   script_options "--map map" "--keep keep=1" -- "$@"
#
# A spec "--NAME VAR" is an option with a value (stored in VAR); "--NAME VAR=VALUE" a flag
# (VAR becomes VALUE). -h or --help prints the script's header (its comment lines after the #!
# line, without the "# ") and exits 0; an unknown argument or a missing value is exit 2.

script_name=$(basename "$0")

# the message `script_name: ...` on stderr and exit 2 (bad arguments, missing inputs)
script_fail() {
  echo "$script_name: $*" >&2
  exit 2
}

script_help() {
  awk 'NR == 1 { next } /^#/ { sub(/^# ?/, ""); print; next } { exit }' "$0"
}

script_options() {
  # (local names with a prefix: printf -v would set a local of the same name, not the caller's)
  local -a _opt_specs=()
  while (($#)) && [[ $1 != -- ]]; do
    _opt_specs+=("$1")
    shift
  done
  (($#)) && shift  # the --
  local _opt_spec _opt_name _opt_target _opt_matched
  while (($#)); do
    [[ $1 == -h || $1 == --help ]] && { script_help; exit 0; }
    _opt_matched=0
    for _opt_spec in "${_opt_specs[@]}"; do
      _opt_name=${_opt_spec%% *}
      _opt_target=${_opt_spec#* }
      [[ $1 == "$_opt_name" ]] || continue
      _opt_matched=1
      if [[ $_opt_target == *=* ]]; then
        printf -v "${_opt_target%%=*}" '%s' "${_opt_target#*=}"
        shift
      else
        (($# >= 2)) || script_fail "$1 needs a value (see --help)"
        printf -v "$_opt_target" '%s' "$2"
        shift 2
      fi
      break
    done
    ((_opt_matched)) || script_fail "unknown argument $1 (see --help)"
  done
}

# exit 2 unless FILE exists
require_file() {
  [[ -f $1 ]] || script_fail "no such file: $1"
}

# exit 2 unless FLEET is an executable (the fleet binary)
require_fleet() {
  [[ -x $1 ]] || script_fail "no fleet binary at $1 (build it first: ./run.sh or ./test.sh)"
}

# exit 2 unless COMMAND is on PATH; HOW says how to get it
require_command() {
  command -v "$1" >/dev/null || script_fail "$1 is needed${2:+ ($2)}"
}

# the Debian packages of those named that are not installed, one a line
missing_packages() {
  local p
  for p in "$@"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || echo "$p"
  done
}
