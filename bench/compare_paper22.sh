#!/usr/bin/env bash
# Every solver on paper22-2d, delta = 0 and 2.5 m, 20 seeds; the Dubins ones at rho = 5 m: mean and best TTE and
# length. usage: bench/compare_paper22.sh [memetic time limit, default 10]
set -euo pipefail
cd "$(dirname "$0")/.."
bench=build/release/bench/survplan_bench_solver
limit=${1:-10}
for solver in som-bezier aa lio som-dubins memetic; do
  echo "== $solver"
  extra=()
  [ "$solver" != som-bezier ] && extra+=(--param rho=5)
  [ "$solver" = memetic ] && extra+=(--time-limit "$limit")
  "$bench" instances/paper22-2d.txt --solver "$solver" --deltas 0,2.5 --seeds 20 "${extra[@]}"
done
