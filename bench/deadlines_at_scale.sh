#!/usr/bin/env bash
# The time-limit promise at the sizes the readers accept (issue #35, finding 7; docs/reliability.md, "Time limits"):
# every solver, and the bounds, under --time-limit 2 on random instances of 2·10^4 and 10^5 locations, one run each,
# with the command's wall time and peak memory (GNU time); Python's etsp_order beside them, and export's mission of
# 12 000 locations (no time limit there). Writes results/deadlines-at-scale.txt.
# Usage: bench/deadlines_at_scale.sh [BUILD] [OUT]   (about 4 minutes on an idle 2-core machine)
set -uo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build/release}
out=${2:-$root/results/deadlines-at-scale.txt}
bin=$build/app/survplan
work=$(mktemp -d /tmp/survplan-scale.XXXXXX)
trap 'rm -rf "$work"' EXIT
"$bin" generate -n 20000 --area 3000x3000 --altitude 5,5 --seed 1 --out "$work/r20000.txt" > /dev/null
"$bin" generate -n 100000 --area 7000x7000 --altitude 5,5 --seed 1 --out "$work/r100000.txt" > /dev/null
limit=2
promise=$(awk -v t=$limit 'BEGIN { g = 0.05 * t; if (g < 0.2) g = 0.2; print t + g }')
{
  echo "# bench/deadlines_at_scale.sh at $(git -C "$root" rev-parse --short HEAD), $(date -u +%F), $(nproc) cores"
  echo "# --time-limit $limit (the promise: return by $promise s), --delta 1; wall and peak memory of the whole command"
  printf '%-8s %-26s %4s %8s %9s  %s\n' n command exit wall_s peak_MB outcome
} > "$out"
broken=0
measure() {  # N LABEL COMMAND...: one row of the table
  local n=$1 label=$2
  shift 2
  /usr/bin/time -f '%e %M' -o "$work/time" timeout 300 "$@" > "$work/log" 2>&1
  local code=$?
  read -r wall kb < <(tail -1 "$work/time")
  local outcome
  outcome=$(grep -E 'feasible|reason|bound|error|cut short|mission of' "$work/log" | tr '\n' ' ' | cut -c1-160)
  printf '%-8s %-26s %4s %8s %9.0f  %s\n' "$n" "$label" "$code" "$wall" "$((kb / 1024))" "$outcome" >> "$out"
}
run() {  # N LABEL COMMAND...: a row under the time-limit promise
  measure "$@"
  local wall
  read -r wall _ < <(tail -1 "$work/time")
  awk -v w="$wall" -v p="$promise" 'BEGIN { exit !(w > p) }' && broken=$((broken + 1))
}
for n in 20000 100000; do
  for s in stop-and-go som-bezier aa lio som-dubins memetic cetsp refine order-search; do
    run $n "solve $s" "$bin" solve "$work/r$n.txt" --solver $s --time-limit $limit --delta 1 --out "$work/$s.json"
  done
  run $n "bound" "$bin" bound "$work/r$n.txt" --time-limit $limit --delta 1
  run $n "bound --flight-time" "$bin" bound "$work/r$n.txt" --flight-time --time-limit $limit --delta 1
done
# The bound of one order (bound --order) of a stop-and-go tour, at the sizes where it ran over.
for n in 100 500 2000; do
  "$bin" generate -n $n --area 600x600 --altitude 5,5 --seed 2 --out "$work/o$n.txt" > /dev/null
  "$bin" solve "$work/o$n.txt" --solver stop-and-go --delta 1 --time-limit 2 --out "$work/o$n.json" > /dev/null 2>&1
  run $n "bound --order" "$bin" bound "$work/o$n.txt" --order "$work/o$n.json" --time-limit $limit --delta 1
done
# Python's etsp_order(points, time_limit=2) on the same random points (the module of $build, Debian's python3).
for n in 20000 100000; do
  measure $n "python etsp_order" env PYTHONPATH="$build/python" /usr/bin/python3 -c "
import sys, survplan
pts = [[float(w) for w in line.split()] for line in open('$work/r$n.txt') if line.strip() and not line.startswith('#')]
order = survplan.etsp_order(pts, time_limit=$limit)
print('a feasible' if sorted(order) == list(range(len(pts))) and order[0] == 0 else 'NOT a', 'tour from 0 of', len(order), 'points')"
  read -r wall _ < <(tail -1 "$work/time")
  awk -v w="$wall" -v p="$promise" 'BEGIN { exit !(w > p) }' && broken=$((broken + 1))
done
echo "# $broken of the runs above returned after $promise s" >> "$out"
# export has no time limit: its mission of a 12 000-location stop-and-go tour, waypoints at the visits and every second
# (it scanned every replayed state for each location: over 60 s before).
"$bin" generate -n 12000 --area 3000x3000 --altitude 5,5 --seed 1 --out "$work/e.txt" > /dev/null
"$bin" solve "$work/e.txt" --solver stop-and-go --delta 1 --time-limit 10 --out "$work/e.json" > /dev/null 2>&1
measure 12000 "export --format plan" "$bin" export "$work/e.json" --format plan --origin 50,14 --out "$work/e.plan"
measure 12000 "export --waypoints samples" "$bin" export "$work/e.json" --format plan --waypoints samples --origin 50,14 \
  --out "$work/s.plan"
cat "$out"
