#!/usr/bin/env bash
# The tiny set of issue #37: 20 random instances of 3-6 locations (plus the depot) in 60 x 40 m, 2D (altitude 0) and
# 3D (altitudes 2-12 m), under two sets of limits (the default 5,2,1,1 and a slower, vertically agile 3,1,2,1.5),
# delta 0 and 2 m in turn. Every order of each is flown by refine three ways and the bound over all orders runs for
# SECONDS (default 60); see bench/exact_flight.cpp. One core.
#   bench/exact_flight.sh ORDERS.csv INSTANCES.csv [SECONDS] [SURVPLAN] [BENCH]
set -euo pipefail
cd "$(dirname "$0")/.."
orders=${1:?usage: bench/exact_flight.sh ORDERS.csv INSTANCES.csv [SECONDS] [SURVPLAN] [BENCH]}
instances=${2:?instances CSV}
seconds=${3:-60}
S=${4:-build/release/app/survplan}
B=${5:-build/release/bench/survplan_bench_exact_flight}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
echo "instance,delta,limits,order,equal_s,exact_s,fine_s,cpu_equal_s,cpu_exact_s,cpu_fine_s,equal_verified,exact_verified,fine_verified" > "$orders.part"
echo "instance,delta,limits,locations,orders,fastest_s,bound_s,gap_pct,stopped_by,bound_cpu_s" > "$instances.part"
for k in $(seq 0 19); do
  n=$((4 + k % 4))                      # 3-6 locations and the depot
  if [ $((k / 4 % 2)) -eq 0 ]; then alt=0,0; dims=2d; else alt=2,12; dims=3d; fi
  if [ $((k / 8 % 2)) -eq 0 ]; then limits=5,2,1,1; else limits=3,1,2,1.5; fi
  if [ $((k % 2)) -eq 0 ]; then delta=0; else delta=2; fi
  file="$work/tiny$k-$dims-n$n.txt"
  "$S" generate -n "$n" --area 60x40 --altitude "$alt" --seed $((100 + k)) --out "$file" > /dev/null
  "$B" "$file" "$delta" "$limits" "$orders.part" "$instances.part" "$seconds"
done
mv "$orders.part" "$orders"
mv "$instances.part" "$instances"
