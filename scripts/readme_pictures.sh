#!/usr/bin/env bash
# Regenerates the small pictures the README shows (renders/readme/*.png): runs each of the
# scenarios (400x400 unless the list says otherwise) rendering one frame (`fleet run --at`).
# Usage: scripts/readme_pictures.sh   (after ./run.sh or ./test.sh has built build/fleet)
set -euo pipefail
cd "$(dirname "$0")/.."
fleet="${FLEET:-build/fleet}"
out=renders/readme
mkdir -p "$out"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
# world  simulated time of the frame (s)  [size, default 400x400]
while read -r world at size; do
  "$fleet" run "worlds/$world.yaml" --size "${size:-400x400}" --at "$at" --out "$work/$world" \
    >/dev/null
  cp "$work/$world/frames/frame_000000.png" "$out/$world.png"
  echo "$out/$world.png (t = $at s)"
  if [ "$world" = crossing ]; then
    cp "$work/$world/coordination.png" "$out/crossing_coordination.png"
    echo "$out/crossing_coordination.png"
  fi
done <<'LIST'
showcase 0
single_static 15
single_dynamic 15
crossing 9.5
crossing_obstacles 9.5
three_robots 9.5
warehouse 30
hills 15
corridor_swap 8 400x200
narrow_crossing 8 400x240
dead_end 0 400x200
corner_swap 12
pocket 9 400x120
circle 8
dense 10
LIST
