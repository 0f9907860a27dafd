#!/usr/bin/env bash
# Checks the man pages help2man generates at build time (cmake/FleetManPages.cmake) against
# the binary they document.
#   man_page_test.sh options FLEET MANDIR DOCSDIR
#       MANDIR holds fleet.1 and one fleet-NAME.1 for every subcommand of `fleet --help` (and
#       no other page); each page's OPTIONS names every long option of its --help, its
#       hand-written sections (DOCSDIR/<page>.h2m, DOCSDIR/man-common.h2m) are in it (EXIT
#       STATUS, with the codes of the --help's "Exit status:", EXAMPLES), its SEE ALSO names
#       every other page, and every long option it names anywhere is an option of `fleet` (the
#       hand-written text has not drifted)
#   man_page_test.sh renders MANDIR
#       groff renders every page with no warning (-ww); exit 77 (skipped) without groff
#   man_page_test.sh skipped
#       exit 77: help2man was not found when the build was configured, no pages are built
set -euo pipefail

mode=${1:-}
if [[ $mode == skipped ]]; then
  echo "help2man was not found at configure time: no man pages built (apt-get install help2man)"
  exit 77
fi
if [[ $mode == renders ]]; then
  mandir=$2
  command -v groff >/dev/null || { echo "groff is not installed: rendering not checked"; exit 77; }
  shopt -s nullglob
  pages=("$mandir"/*.1)
  ((${#pages[@]} > 0)) || { echo "no pages in $mandir"; exit 1; }
  failures=0
  for page in "${pages[@]}"; do
    warnings=$(LC_ALL=C.UTF-8 groff -man -Tutf8 -ww -z "$page" 2>&1 >/dev/null)
    [[ -z $warnings ]] || { echo "$page: groff warns:"; echo "$warnings"; failures=$((failures + 1)); }
  done
  ((failures == 0)) || exit 1
  echo "${#pages[@]} pages render without warnings"
  exit 0
fi
[[ $mode == options ]] || {
  echo "usage: man_page_test.sh options FLEET MANDIR DOCSDIR | renders MANDIR | skipped" >&2
  exit 2
}
fleet=$2
mandir=$3
docs=$4

# a page's text with roff's \- as - and no font changes, one line per source line
page_text() { sed -E 's/\\-/-/g; s/\\f[BIRP]//g; s/\\[,/&]//g' "$1"; }
# the lines of section `.SH NAME` up to the next .SH
section() { awk -v name="$1" '/^\.SH /{on = ($0 == ".SH " name || $0 == ".SH \"" name "\"")} on'; }
# the long options of a --help text (the option column: lines starting with "  -")
options() { grep -E '^ +-' | grep -oE -- '--[a-z][a-z-]*' | sort -u; }
# does text $2 name option (or word) $1, as a whole word? (bash's regex: no process per test)
names() { [[ $2 =~ (^|[^a-z-])$1([^a-z-]|$) ]]; }

failures=0
fail() { echo "$*"; failures=$((failures + 1)); }

declare -A help opts  # each page's --help text and its long options
help[fleet]=$("$fleet" --help)
commands=$(sed -n '/^Subcommands:/,/^$/p' <<<"${help[fleet]}" | awk '/^  [a-z]/ {print $1}')
[[ -n $commands ]] || { echo "no subcommands in \`fleet --help\`"; exit 1; }
pages=(fleet)
for c in $commands; do
  pages+=("fleet-$c")
  help[fleet-$c]=$("$fleet" "$c" --help)
done
declare -A known  # every long option of fleet and its subcommands
for p in "${pages[@]}"; do
  opts[$p]=$(options <<<"${help[$p]}")
  for o in ${opts[$p]}; do known[$o]=1; done
done
# the codes of the --help's "Exit status: 0 success; 1 ...; ...", which EXIT STATUS stands for
help_codes=$(grep -oE '^Exit status: .*' <<<"${help[fleet]}" | grep -oE '(: |; )[0-9]+ ' | tr -dc '0-9\n')

for p in "${pages[@]}"; do
  file=$mandir/$p.1
  [[ -f $file ]] || { fail "$file: missing"; continue; }
  [[ $p == fleet || -f $docs/$p.h2m ]] ||
    fail "$docs/$p.h2m: missing (the DESCRIPTION details and EXAMPLES of $p.1)"
  text=$(page_text "$file")
  options_section=$(section OPTIONS <<<"$text")
  for o in ${opts[$p]}; do
    names "$o" "$options_section" || fail "$file: OPTIONS does not describe $o"
  done
  if [[ $p == fleet ]]; then
    for c in $commands; do
      [[ $'\n'$options_section$'\n' == *$'\n'$c$'\n'* ]] ||
        fail "$file: OPTIONS does not list the subcommand $c"
    done
  fi
  [[ -n $(section EXAMPLES <<<"$text") ]] || fail "$file: no section EXAMPLES"
  page_codes=$(section "EXIT STATUS" <<<"$text" | awk 'prev == ".TP" && $1 == ".B" {print $2} {prev = $0}')
  [[ -n $help_codes && $help_codes == "$page_codes" ]] ||
    fail "$file: EXIT STATUS lists codes" $page_codes "but the --help" $help_codes
  see_also=$(section "SEE ALSO" <<<"$text")
  for other in "${pages[@]}"; do
    [[ $other == "$p" ]] && continue
    [[ $'\n'$see_also == *$'\n'".BR $other (1)"* ]] || fail "$file: SEE ALSO does not name $other(1)"
  done
  # every option the page names, hand-written text included, is one of fleet's
  for o in $(grep -oE -- '(^|[^a-z-])--[a-z][a-z-]*' <<<"$text" | grep -oE -- '--[a-z-]+' | sort -u); do
    [[ -n ${known[$o]:-} ]] || fail "$file: names $o, which no --help of fleet has"
  done
done
# no page or include of a subcommand that is no more
shopt -s nullglob
for file in "$mandir"/*.1 "$docs"/fleet*.h2m; do
  p=$(basename "${file%.*}")
  [[ " ${pages[*]} " == *" $p "* ]] || fail "$file: no subcommand ${p#fleet-} in \`fleet --help\`"
done
((failures == 0)) || exit 1
echo "${#pages[@]} pages in $mandir describe every option of fleet and its $(wc -w <<<"$commands") subcommands"
