#!/usr/bin/env bash
# The bound's targets (docs/bounds.md): each instance 5 times, the median wall time of `survplan bound` and what
# it proved. Usage: bench/bounds.sh [SURVPLAN]   (default build/release/app/survplan)
set -euo pipefail
cd "$(dirname "$0")/.."
S=${1:-build/release/app/survplan}
run() {  # name, then the arguments of survplan bound
  local name=$1 times=() line
  shift
  for _ in 1 2 3 4 5; do
    line=$("$S" bound "$@" | tr '\n' ' ')
    times+=("$(grep -oE '[0-9.]+ s $' <<< "$line" | cut -d' ' -f1)")
  done
  local median
  median=$(printf '%s\n' "${times[@]}" | sort -g | sed -n 3p)
  local first
  first=$(grep -oE 'lower bound [0-9.]+ m, best tour [0-9.]+ m, gap [0-9.]+ %, (not )?proven \([a-zA-Z ]+\), [0-9]+ nodes' <<< "$line" | head -1)
  local tte
  tte=$(grep -oE 'TTE lower bound [0-9.]+ s' <<< "$line")
  echo "$name | $first | $tte | median ${median} s"
}
run concentricCircles1 instances/cetsp/concentricCircles1.txt
run rotatingDiamonds1 instances/cetsp/rotatingDiamonds1.txt
run bubbles1 instances/cetsp/bubbles1.txt
for d in 0 2.5 5; do run "paper22-2d delta $d" instances/paper22-2d.txt --delta "$d"; done
for d in 2.5 5; do run "paper22-3d delta $d" instances/paper22-3d.txt --delta "$d"; done
