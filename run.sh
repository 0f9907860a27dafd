#!/usr/bin/env bash
# Fleet's main job: set up (installs what is missing, builds), then simulate a world headless
# and write its outputs under renders/<world>/. Usage: ./run.sh [WORLD.yaml]
set -euo pipefail
cd "$(dirname "$0")"
source scripts/setup.sh
# the unit tests: ./test.sh; the benchmarks: BENCHMARKS.md
FLEET_CMAKE_ARGS="-DFLEET_BUILD_UNIT_TESTS=OFF -DFLEET_BUILD_BENCHMARKS=OFF" fleet_setup
world="${1:-worlds/single_dynamic.yaml}"
name="$(basename "$world" .yaml)"
echo "fleet: running $world" >&2
./build/fleet run "$world" --out "renders/$name"
