#!/usr/bin/env bash
# The installed Fleet, used as another project would use it:
#   package_test.sh BUILD_DIR CONSUMER_DIR [CMAKE_ARGS...]
# installs BUILD_DIR to a temporary prefix (`cmake --install`), checks what the prefix holds
# (the binary runs and prints its version; with FLEET_MAN_PAGES=ON in the environment, the man
# pages: fleet.1 and fleet-NAME.1 for every subcommand of the installed `fleet --help`), then
# configures, builds and runs CONSUMER_DIR (find_package(fleet); fleet::planning,
# fleet::render) against it with CMAKE_ARGS.
set -euo pipefail
build=$1
consumer=$2
shift 2
tmp=$(mktemp -d "${TMPDIR:-/tmp}/fleet_package.XXXXXX")
trap 'rm -rf "$tmp"' EXIT
prefix=$tmp/prefix

cmake --install "$build" --prefix "$prefix" >/dev/null
for f in bin/fleet include/fleet/version.hpp \
         include/fleet/planning/grid_planner.hpp include/fleet/render/plot_canvas.hpp \
         include/fleet/views/scene_builder.hpp lib/libfleet_render.a lib/libfleet_views.a \
         lib/cmake/fleet/fleetConfig.cmake; do
  [[ -f $prefix/$f ]] || { echo "not installed: $f"; ls -R "$prefix" | head -50; exit 1; }
done
"$prefix/bin/fleet" --version
if [[ ${FLEET_MAN_PAGES:-OFF} == ON ]]; then
  pages=(fleet)
  for c in $("$prefix/bin/fleet" --help | sed -n '/^Subcommands:/,/^$/p' | awk '/^  [a-z]/ {print $1}'); do
    pages+=("fleet-$c")
  done
  for p in "${pages[@]}"; do
    [[ -f $prefix/share/man/man1/$p.1 ]] || { echo "not installed: share/man/man1/$p.1"; exit 1; }
  done
  echo "${#pages[@]} man pages installed: ${pages[*]}"
fi

cmake -S "$consumer" -B "$tmp/build" -DCMAKE_PREFIX_PATH="$prefix" "$@" >"$tmp/configure.log" ||
  { cat "$tmp/configure.log"; exit 1; }
cmake --build "$tmp/build" >"$tmp/build.log" 2>&1 || { cat "$tmp/build.log"; exit 1; }
"$tmp/build/plan_one_query"
"$tmp/build/draw_one_image"
