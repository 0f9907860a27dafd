#!/usr/bin/env bash
# Fleet's main job: set up (installs what is missing, builds), then plan every robot of a
# world with D* and print the paths. Usage: ./run.sh [WORLD.yaml]
set -euo pipefail
cd "$(dirname "$0")"
source scripts/setup.sh
fleet_setup
world="${1:-worlds/showcase.yaml}"
echo "fleet: planning $world" >&2
./build/fleet plan "$world"
