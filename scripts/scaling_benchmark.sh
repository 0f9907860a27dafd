#!/usr/bin/env bash
# Scaling benchmark (issue 15): N robots with seeded random far-apart tasks
# (`scenario: {random: {agents: N, seed: S, min_distance: 100}}`) on MovingAI's Berlin_1_256
# (256 x 256), run headless with `fleet run --no-frames` under /usr/bin/time -v; prints a
# markdown table: simulated seconds, wall seconds, x real time (simulated / wall), wall
# seconds per simulated second, coordination rounds, status and peak memory (maximum
# resident set size).
#
#   scripts/scaling_benchmark.sh [--robots "10 30 100 300 1000"] [--strategies "combined none"]
#                                [--seed 1] [--fleet build/fleet] [--map FILE.map]
#   SCALING_TIMEOUT=1800   seconds allowed per run (a longer run is reported as a timeout)
set -euo pipefail

cd "$(dirname "${BASH_SOURCE[0]}")/.."
source scripts/options.sh
robots="10 30 100 300 1000"
strategies="combined none"
seed=1
fleet=build/fleet
map=tests/data/movingai/Berlin_1_256.map
timeout_seconds=${SCALING_TIMEOUT:-1800}

script_options "--robots robots" "--strategies strategies" "--seed seed" "--fleet fleet" \
  "--map map" -- "$@"
require_file "$map"
require_fleet "$fleet"
[[ -x /usr/bin/time ]] || script_fail "/usr/bin/time is needed (apt install time)"
require_command python3

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mapPath=$(realpath "$map")

echo "| robots | strategy | status | simulated (s) | wall (s) | × real time | wall s per simulated s | coordination rounds | peak memory (MB) |"
echo "|---|---|---|---|---|---|---|---|---|"
for strategy in $strategies; do
  for n in $robots; do
    world=$work/scale_${strategy}_$n.yaml
    cat > "$world" <<YAML
name: scale_${strategy}_$n
map: {movingai: $mapPath}
scenario: {random: {agents: $n, seed: $seed, min_distance: 100}}
coordination: {strategy: $strategy}
sim: {dt: 0.05, max_time: 600}
YAML
    out=$work/out_${strategy}_$n
    rc=0
    timeout "$timeout_seconds" /usr/bin/time -v -o "$work/time_${strategy}_$n.txt" \
      "$fleet" run "$world" --no-frames --out "$out" >"$work/log_${strategy}_$n.txt" 2>&1 || rc=$?
    python3 - "$out/summary.json" "$work/time_${strategy}_$n.txt" "$n" "$strategy" "$rc" <<'PY'
import json, re, sys
summary, timing, n, strategy, rc = sys.argv[1:6]
wall = peak = None
try:
    text = open(timing).read()
    m = re.search(r"Elapsed \(wall clock\) time \(h:mm:ss or m:ss\): (\S+)", text)
    if m:
        parts = [float(p) for p in m.group(1).split(":")]
        wall = sum(p * 60 ** (len(parts) - 1 - i) for i, p in enumerate(parts))
    m = re.search(r"Maximum resident set size \(kbytes\): (\d+)", text)
    if m:
        peak = int(m.group(1)) / 1024
except OSError:
    pass
try:
    s = json.load(open(summary))
except (OSError, ValueError):
    status = "timeout" if rc == "124" else f"failed (exit {rc})"
    print(f"| {n} | {strategy} | {status} | — | {wall or 0:.1f} | — | — | — | {peak or 0:.0f} |")
    sys.exit(0)
sim = s["time"]
print(f"| {n} | {strategy} | {s['status']} | {sim:.1f} | {wall:.1f} | {sim / wall:.1f}× | "
      f"{wall / sim:.4f} | {s['coordination_rounds']} | {peak:.0f} |")
PY
  done
done
