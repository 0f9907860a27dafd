#!/usr/bin/env bash
# Checks docs/fleet.1 against the binary it documents.
#   man_page_test.sh options FLEET MANPAGE   every subcommand of `fleet --help` has its .SS
#                                            section, and each option of its --help is there
#   man_page_test.sh renders MANPAGE         groff renders the page with no warning (-ww);
#                                            exit 77 (skipped) when groff is not installed
set -euo pipefail

mode=$1
if [[ $mode == renders ]]; then
  page=$2
  command -v groff >/dev/null || { echo "groff is not installed: rendering not checked"; exit 77; }
  warnings=$(LC_ALL=C.UTF-8 groff -man -Tutf8 -ww -z "$page" 2>&1 >/dev/null)
  [[ -z $warnings ]] || { echo "$page: groff warns:"; echo "$warnings"; exit 1; }
  echo "$page renders without warnings"
  exit 0
fi
[[ $mode == options ]] || { echo "usage: man_page_test.sh options FLEET MANPAGE | renders MANPAGE" >&2; exit 2; }
fleet=$2
page=$3

# the page's text with roff's \- as -, one line per source line
text=$(sed 's/\\-/-/g' "$page")
# the lines of section `.SS NAME ...` up to the next .SS or .SH
section() { awk -v name="$1" '/^\.S[SH] /{on = ($1 == ".SS" && $2 == name)} on' <<<"$text"; }
# the long options of a --help text (the option column: lines starting with "  -")
options() { grep -E '^ +-' | grep -oE -- '--[a-z][a-z-]*' | sort -u; }

failures=0
commands=$("$fleet" --help | sed -n '/^Subcommands:/,/^$/p' | awk 'NF && !/:$/ {print $1}')
[[ -n $commands ]] || { echo "no subcommands in \`fleet --help\`"; exit 1; }
for c in $commands; do
  body=$(section "$c")
  if [[ -z $body ]]; then
    echo "$page: no section .SS $c"
    failures=$((failures + 1))
    continue
  fi
  for o in $("$fleet" "$c" --help | options); do
    [[ $o == --help ]] && continue
    grep -qE -- "(^|[^a-z-])$o([^a-z-]|$)" <<<"$body" || {
      echo "$page: section $c does not describe $o"
      failures=$((failures + 1))
    }
  done
done
options_section=$(awk '/^\.S[SH] /{on = ($0 == ".SH OPTIONS")} on' <<<"$text")
for o in $("$fleet" --help | options); do
  grep -qE -- "(^|[^a-z-])$o([^a-z-]|$)" <<<"$options_section" || {
    echo "$page: OPTIONS does not describe $o"
    failures=$((failures + 1))
  }
done
((failures == 0)) || exit 1
echo "$page describes every subcommand and option of $(echo $commands | wc -w) subcommands"
