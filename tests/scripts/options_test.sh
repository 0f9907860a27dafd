#!/usr/bin/env bash
# scripts/options.sh: what the scripts' option parsing, --help and checks do, on a throw-away
# script that uses them as scripts/*.sh do.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cat >"$tmp/demo.sh" <<DEMO
#!/usr/bin/env bash
# Demo: the header --help prints.
#   demo.sh [--name N] [--keep]
set -euo pipefail
source "$root/scripts/options.sh"
name=default
keep=0
script_options "--name name" "--keep keep=1" -- "\$@"
[[ \$name != need-file ]] || require_file "$tmp/absent"
echo "name=\$name keep=\$keep"
DEMO
chmod +x "$tmp/demo.sh"

failures=0
# expect WANTED_STATUS WANTED_OUTPUT ARGS...: the demo's exit status and its stdout + stderr
expect() {
  local want_status=$1 want_output=$2 status=0 output
  shift 2
  output=$("$tmp/demo.sh" "$@" 2>&1) || status=$?
  if [[ $status != "$want_status" || $output != "$want_output" ]]; then
    echo "demo.sh $*: exit $status, output <$output>; wanted exit $want_status, <$want_output>"
    failures=$((failures + 1))
  fi
}
expect 0 "name=default keep=0"
expect 0 "name=a b keep=1" --keep --name "a b"
expect 0 "name=--keep keep=0" --name --keep
expect 0 "Demo: the header --help prints."$'\n'"  demo.sh [--name N] [--keep]" --help
expect 0 "Demo: the header --help prints."$'\n'"  demo.sh [--name N] [--keep]" --keep -h
expect 2 "demo.sh: unknown argument --nmae (see --help)" --nmae x
expect 2 "demo.sh: --name needs a value (see --help)" --name
expect 2 "demo.sh: no such file: $tmp/absent" --name need-file

# missing_packages names exactly the packages that are not installed
missing=$(bash -c "source '$root/scripts/options.sh'; missing_packages bash fleet-no-such-package")
[[ $missing == fleet-no-such-package ]] || {
  echo "missing_packages bash fleet-no-such-package: <$missing>"
  failures=$((failures + 1))
}
((failures == 0)) && echo "scripts/options.sh: all cases as expected"
((failures == 0))
