#!/usr/bin/env bash
# MAPF benchmark (issue 12): runs `fleet run --map --scen --agents N --offset K --no-frames` on
# MovingAI instances and prints a markdown table per team size N: runs solved of those tried
# (solved = every robot reached its goal and Box2D reported no robot-robot and no
# robot-obstacle contact), the median wall time of the solved runs, the median over solved
# runs of (sum of arrival times) / (sum of the robots' octile optimal lengths at speed 1, the
# .scen rows' 9th column), and the median planning time (plan + coordinate seconds of the
# run's timings.json: the t = 0 plans and the team's coordination).
#
#   scripts/mapf_benchmark.sh [--map FILE.map] [--scen FILE.scen] [--agents "10 20 ..."]
#                             [--offsets "0 100 ..."] [--max-time S] [--fleet build/fleet]
#   --max-time S       simulated seconds a run may take (`--param sim.max_time=S`; default the
#                      world's 300 s: a team whose plan is longer ends as `timeout`, unsolved)
#   MAPF_TIMEOUT=120   seconds allowed per run (a run that takes longer is tried, not solved)
#
# An offset that does not leave N rows of the .scen file is skipped (and said so).
set -euo pipefail

cd "$(dirname "${BASH_SOURCE[0]}")/.."
source scripts/options.sh
map=tests/data/movingai/random-32-32-10.map
scen=
agents="10 20 50 100 150 200 300"
offsets="0 100 200 300 400"
fleet=build/fleet
max_time=
timeout_seconds=${MAPF_TIMEOUT:-120}

script_options "--map map" "--scen scen" "--agents agents" "--offsets offsets" \
  "--max-time max_time" "--fleet fleet" -- "$@"
params=()
[[ -n "$max_time" ]] && params=(--param "sim.max_time=$max_time")
[[ -n "$scen" ]] || scen=${map%.map}-random-1.scen
require_file "$map"
require_file "$scen"
require_fleet "$fleet"
require_command python3

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
results=$work/results.tsv  # N, offset, outcome, wall seconds, cost ratio, planning seconds
: >"$results"
notes=$work/notes.txt
: >"$notes"

# query rows of the .scen file (non-empty lines after `version 1`)
rows=$(tail -n +2 "$scen" | grep -c -v '^\r\?$' || true)

# one run's summary.json -> "solved ratio planning" (ratio and planning "-" when unknown)
judge() {
  python3 - "$1" "$scen" "$2" "$3" <<'EOF'
import json, math, os, sys
summary_path, scen_path, offset, n = sys.argv[1], sys.argv[2], int(sys.argv[3]), int(sys.argv[4])
with open(summary_path) as f:
    s = json.load(f)
robots = s["robots"]
solved = (all(r["reached_goal"] for r in robots) and s["robot_robot_contacts"] == 0
          and s["robot_obstacle_contacts"] == 0)
# the rows fleet used: from `offset` on, skipping a row whose start or goal an earlier robot has
with open(scen_path) as f:
    lines = [l.rstrip("\r\n") for l in f][1:]
starts, goals, optimal = set(), set(), []
for line in lines:
    if not line:
        continue
    if offset > 0:
        offset -= 1
        continue
    fields = line.split("\t")
    start, goal = (fields[4], fields[5]), (fields[6], fields[7])
    if start in starts or goal in goals:
        continue
    starts.add(start); goals.add(goal); optimal.append(float(fields[8]))
    if len(optimal) == n:
        break
ratio = "-"
if solved and len(optimal) == len(robots) and sum(optimal) > 0:
    ratio = repr(sum(r["arrival_time"] for r in robots) / sum(optimal))  # speed 1 cell/s
planning = "-"
timings_path = os.path.join(os.path.dirname(summary_path), "timings.json")
if os.path.exists(timings_path):
    with open(timings_path) as f:
        t = json.load(f)
    v = t.get("plan", 0.0) + t.get("coordinate", 0.0)
    if math.isfinite(v):
        planning = repr(float(v))
print("solved" if solved else "unsolved", ratio, planning)
EOF
}

for n in $agents; do
  for k in $offsets; do
    if (( k + n > rows )); then
      echo "N = $n, offset $k: skipped, $scen has only $rows rows" >>"$notes"
      continue
    fi
    out=$work/n${n}_o${k}
    began=$(date +%s.%N)
    status=0
    timeout "$timeout_seconds" "$fleet" run --map "$map" --scen "$scen" --agents "$n" \
      --offset "$k" --no-frames "${params[@]}" --out "$out" >"$work/log.txt" 2>&1 || status=$?
    ended=$(date +%s.%N)
    wall=$(python3 -c "print(repr($ended - $began))")
    if (( status == 124 )); then
      printf '%s\t%s\ttimeout\t%s\t-\t-\n' "$n" "$k" "$wall" >>"$results"
      echo "N = $n, offset $k: timed out after ${timeout_seconds} s" >>"$notes"
    elif (( status == 2 )); then  # e.g. fewer distinct rows than N
      echo "N = $n, offset $k: skipped, $(head -n 1 "$work/log.txt")" >>"$notes"
    elif [[ -f "$out/summary.json" ]]; then
      judged=$(judge "$out/summary.json" "$k" "$n") || judged="failed - -"
      read -r outcome ratio planning <<<"$judged"
      printf '%s\t%s\t%s\t%s\t%s\t%s\n' "$n" "$k" "$outcome" "$wall" "$ratio" "$planning" \
        >>"$results"
    else
      printf '%s\t%s\tfailed\t%s\t-\t-\n' "$n" "$k" "$wall" >>"$results"
      echo "N = $n, offset $k: fleet exited $status: $(tail -n 1 "$work/log.txt")" >>"$notes"
    fi
    rm -rf "$out"
  done
done

echo "MAPF: $map, $scen ($rows rows), timeout ${timeout_seconds} s per run${max_time:+, sim.max_time $max_time s}"
echo
python3 - "$results" "$agents" <<'EOF'
import statistics, sys
rows = [l.rstrip("\n").split("\t") for l in open(sys.argv[1]) if l.strip()]
with_planning = any(r[5] != "-" for r in rows)
def median(values, digits):
    return f"{statistics.median(values):.{digits}f}" if values else "—"
header = "| N | solved/tried | median wall (s) | median sum of arrivals / sum of optimal |"
rule = "|---|---|---|---|"
if with_planning:
    header += " median planning (s) |"
    rule += "---|"
print(header)
print(rule)
for n in sys.argv[2].split():
    runs = [r for r in rows if r[0] == n]
    solved = [r for r in runs if r[2] == "solved"]
    line = (f"| {n} | {len(solved)}/{len(runs)} | {median([float(r[3]) for r in solved], 2)} | "
            f"{median([float(r[4]) for r in solved if r[4] != '-'], 3)} |")
    if with_planning:
        line += f" {median([float(r[5]) for r in solved if r[5] != '-'], 3)} |"
    print(line)
EOF
if [[ -s "$notes" ]]; then
  echo
  sed 's/^/- /' "$notes"
fi
