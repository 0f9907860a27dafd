#!/usr/bin/env bash
# Regenerates the small pictures the README shows (renders/readme/*.png): runs each of the
# scenarios (400x400 unless the list says otherwise) and keeps one frame of each.
# Usage: scripts/readme_pictures.sh   (after ./run.sh or ./test.sh has built build/fleet)
set -euo pipefail
cd "$(dirname "$0")/.."
fleet="${FLEET:-build/fleet}"
out=renders/readme
mkdir -p "$out"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
# world  frame-to-keep (10 frames per simulated second)  [size, default 400x400]
while read -r world frame size; do
  "$fleet" run "worlds/$world.yaml" --size "${size:-400x400}" --out "$work/$world" >/dev/null
  cp "$work/$world/frames/frame_$(printf %06d "$frame").png" "$out/$world.png"
  echo "$out/$world.png (t = $((frame / 10)).$((frame % 10)) s)"
  if [ "$world" = crossing ]; then
    cp "$work/$world/coordination.png" "$out/crossing_coordination.png"
    echo "$out/crossing_coordination.png"
  fi
done <<'LIST'
showcase 0
single_static 150
single_dynamic 150
crossing 95
crossing_obstacles 95
three_robots 95
warehouse 300
hills 150
corridor_swap 80 400x200
narrow_crossing 80 400x240
dead_end 0 400x200
corner_swap 120
pocket 90 400x120
circle 80
dense 100
LIST
