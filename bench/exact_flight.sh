#!/usr/bin/env bash
# The tiny set of issue #37: 20 random instances of 3-6 locations (plus the depot) in 60 x 40 m, 2D (altitude 0) and
# 3D (altitudes 2-12 m), under two sets of limits (the default 5,2,1,1 and a slower, vertically agile 3,1,2,1.5),
# delta 0 and 2 m in turn. Every order of each is flown by refine three ways and the bound over all orders runs for
# SECONDS (default 60); see bench/exact_flight.cpp. With ORDER_BOUNDS.csv, the fastest order of each instance in
# ORDERS.csv (which must exist: the first run's) then gets its own bound at 8 and 16 steps per leg, 120 s each,
# and nothing else runs. One core.
#   bench/exact_flight.sh ORDERS.csv INSTANCES.csv [SECONDS] [SURVPLAN] [BENCH] [ORDER_BOUNDS.csv]
set -euo pipefail
cd "$(dirname "$0")/.."
orders=${1:?usage: bench/exact_flight.sh ORDERS.csv INSTANCES.csv [SECONDS] [SURVPLAN] [BENCH] [ORDER_BOUNDS.csv]}
instances=${2:?instances CSV}
seconds=${3:-60}
S=${4:-build/release/app/survplan}
B=${5:-build/release/bench/survplan_bench_exact_flight}
order_bounds=${6:-}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
if [ -z "$order_bounds" ]; then
  echo "instance,delta,limits,order,equal_s,exact_s,fine_s,cpu_equal_s,cpu_exact_s,cpu_fine_s,equal_verified,exact_verified,fine_verified" > "$orders.part"
  echo "instance,delta,limits,locations,orders,fastest_s,bound_s,gap_pct,stopped_by,bound_cpu_s" > "$instances.part"
else
  echo "instance,delta,limits,order,exact_s,samples,bound_s,gap_pct,converged,bound_cpu_s" > "$order_bounds.part"
fi
for k in $(seq 0 19); do
  n=$((4 + k % 4))                      # 3-6 locations and the depot
  if [ $((k / 4 % 2)) -eq 0 ]; then alt=0,0; dims=2d; else alt=2,12; dims=3d; fi
  if [ $((k / 8 % 2)) -eq 0 ]; then limits=5,2,1,1; else limits=3,1,2,1.5; fi
  if [ $((k % 2)) -eq 0 ]; then delta=0; else delta=2; fi
  file="$work/tiny$k-$dims-n$n.txt"
  "$S" generate -n "$n" --area 60x40 --altitude "$alt" --seed $((100 + k)) --out "$file" > /dev/null
  if [ -z "$order_bounds" ]; then
    "$B" "$file" "$delta" "$limits" "$orders.part" "$instances.part" "$seconds"
  else
    fastest=$(/usr/bin/python3 - "$orders" "tiny$k-$dims-n$n" <<'PY'
import csv, sys
rows = [r for r in csv.DictReader(open(sys.argv[1])) if r["instance"] == sys.argv[2] and r["exact_verified"] == "1"]
print(min(rows, key=lambda r: float(r["exact_s"]))["order"])
PY
)
    "$B" --order-bound "$file" "$delta" "$limits" "$fastest" 120 >> "$order_bounds.part"
  fi
done
if [ -z "$order_bounds" ]; then
  mv "$orders.part" "$orders"
  mv "$instances.part" "$instances"
else
  mv "$order_bounds.part" "$order_bounds"
fi
