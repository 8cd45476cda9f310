#!/usr/bin/env bash
# The CI slowdown check: CPU times of survplan's workloads as ratios to a calibration workload that no build of
# survplan can change (bench/calibration.cpp, compiled here with c++ -O2), timed alternately in the same run, the least of
# REPS each (interference only ever adds time); fails when a ratio exceeds FACTOR times its committed value in results/slowdown.csv (default 1.5).
# Usage: scripts/slowdown.sh [build dir, default build/release] [--write] ; --write records the ratios instead.
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build/release}
mode=${2:-check}
survplan=$build/app/survplan
bench=$build/bench/survplan_bench_tte
reps=${SLOWDOWN_REPS:-7}
factor=${SLOWDOWN_FACTOR:-1.5}
yardstick=$build/slowdown-calibration
c++ -O2 -std=c++17 -fno-math-errno -o "$yardstick" bench/calibration.cpp
calibration() { "$yardstick"; }
cpu_of() {  # the "X s CPU" that survplan solve prints
  "$survplan" solve "$@" | sed -n 's/.* \([0-9.]*\) s CPU.*/\1/p'
}
tte_ns() {  # ns per sample of the TTE of the 22-curve tour
  "$bench" --benchmark_filter='BM_TourTTE/paper22_2d/200$' --benchmark_min_time=0.2 2>/dev/null |
    sed -n 's/.*per_sample=\([0-9.]*\)ns.*/\1/p'
}
declare -A samples
for ((i = 0; i < reps; i++)); do
  samples[calibration]+=" $(calibration)"
  samples[som-bezier]+=" $(cpu_of instances/paper22-2d.txt --delta 2.5 --seed 1)"
  samples[calibration]+=" $(calibration)"
  samples[lio]+=" $(cpu_of instances/random50-2d.txt --solver lio --delta 2.5 --rho 5)"
  samples[calibration]+=" $(calibration)"
  samples[tte]+=" $(tte_ns)"
done
least() { tr ' ' '\n' | grep -v '^$' | sort -g | head -n 1; }
cal=$(echo "${samples[calibration]}" | least)
out=$(mktemp)
echo "workload,ratio" > "$out"
for w in som-bezier lio tte; do
  m=$(echo "${samples[$w]}" | least)
  echo "$w,$(awk -v m="$m" -v c="$cal" 'BEGIN {printf "%.4f", m / c}')" >> "$out"
done
if [ "$mode" = "--write" ]; then
  mv "$out" results/slowdown.csv
  echo "slowdown: wrote results/slowdown.csv (calibration $cal s)"; cat results/slowdown.csv
  exit 0
fi
status=0
while IFS=, read -r w ratio; do
  [ "$w" = workload ] && continue
  ref=$(awk -F, -v w="$w" '$1 == w {print $2}' results/slowdown.csv)
  [ -n "$ref" ] || { echo "slowdown: $w has no committed ratio in results/slowdown.csv" >&2; status=1; continue; }
  verdict=$(awk -v r="$ratio" -v ref="$ref" -v f="$factor" 'BEGIN {print (r > f * ref) ? "SLOWER" : "ok"}')
  printf "slowdown: %-11s ratio %s, committed %s (%.2fx): %s\n" "$w" "$ratio" "$ref" \
    "$(awk -v r="$ratio" -v ref="$ref" 'BEGIN {print r / ref}')" "$verdict"
  [ "$verdict" = ok ] || status=1
done < "$out"
rm -f "$out"
[ $status -eq 0 ] && echo "slowdown: no workload above ${factor}x its committed ratio (calibration $cal s)"
exit $status
