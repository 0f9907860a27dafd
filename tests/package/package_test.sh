#!/usr/bin/env bash
# The installed Fleet, used as another project would use it:
#   package_test.sh BUILD_DIR CONSUMER_DIR [CMAKE_ARGS...]
# installs BUILD_DIR to a temporary prefix (`cmake --install`), checks what the prefix holds
# (the binary runs and prints its version, the man page), then configures, builds and runs
# CONSUMER_DIR (find_package(fleet); fleet::planning, fleet::render) against it with CMAKE_ARGS.
set -euo pipefail
build=$1
consumer=$2
shift 2
tmp=$(mktemp -d "${TMPDIR:-/tmp}/fleet_package.XXXXXX")
trap 'rm -rf "$tmp"' EXIT
prefix=$tmp/prefix

cmake --install "$build" --prefix "$prefix" >/dev/null
for f in bin/fleet share/man/man1/fleet.1 include/fleet/version.hpp \
         include/fleet/planning/grid_planner.hpp include/fleet/render/plot_canvas.hpp \
         include/fleet/views/scene_builder.hpp lib/libfleet_render.a lib/libfleet_views.a \
         lib/cmake/fleet/fleetConfig.cmake; do
  [[ -f $prefix/$f ]] || { echo "not installed: $f"; ls -R "$prefix" | head -50; exit 1; }
done
"$prefix/bin/fleet" --version

cmake -S "$consumer" -B "$tmp/build" -DCMAKE_PREFIX_PATH="$prefix" "$@" >"$tmp/configure.log" ||
  { cat "$tmp/configure.log"; exit 1; }
cmake --build "$tmp/build" >"$tmp/build.log" 2>&1 || { cat "$tmp/build.log"; exit 1; }
"$tmp/build/plan_one_query"
"$tmp/build/draw_one_image"
