#!/usr/bin/env bash
# The tiny set of issue #37: 20 random instances of 3-6 locations (plus the depot) in 60 x 40 m, 2D (altitude 0) and
# 3D (altitudes 2-12 m), under two sets of limits (the default 5,2,1,1 and a slower, vertically agile 3,1,2,1.5),
# delta 0 and 2 m in turn (bench/exact_flight.cpp says what each phase does). One core; each phase resumes: an
# instance already in its file is skipped.
#   bench/exact_flight.sh orders ORDERS.csv                every order flown three ways
#   bench/exact_flight.sh bound ORDERS.csv OUT.csv [S]     the bound over all orders, S seconds (default 60)
#   bench/exact_flight.sh order-bound ORDERS.csv OUT.csv   the fastest order's own bound, 120 s per count
#   bench/exact_flight.sh estimates ORDERS.csv OUT.csv     every order's screening estimates (sketch, coarse, point mass)
# SURVPLAN and BENCH name the binaries (default build/release's); INSTANCES the instance numbers to run (default
# 0-19; two lists in two files run a phase on both cores, each file's rows as one run would write them).
# ORDERS (orders such as 0-2-1-3, joined by commas) limits the orders phase to those.
set -euo pipefail
cd "$(dirname "$0")/.."
phase=${1:?usage: bench/exact_flight.sh orders|bound|order-bound|estimates ORDERS.csv [OUT.csv] [SECONDS]}
orders=${2:?the orders CSV}
S=${SURVPLAN:-build/release/app/survplan}
B=${BENCH:-build/release/bench/survplan_bench_exact_flight}
case "$phase" in
  orders) out=$orders
          header="instance,delta,limits,order,equal_s,exact_s,fine_s,cpu_equal_s,cpu_exact_s,cpu_fine_s,equal_verified,exact_verified,fine_verified" ;;
  bound) out=${3:?the output CSV}; seconds=${4:-60}
         header="instance,delta,limits,locations,fastest_s,bound_s,gap_pct,stopped_by,bound_cpu_s" ;;
  order-bound) out=${3:?the output CSV}
               header="instance,delta,limits,order,exact_s,samples,bound_s,gap_pct,converged,bound_cpu_s" ;;
  estimates) out=${3:?the output CSV}
             header="instance,delta,limits,order,sketch_s,coarse_s,point_mass_s,cpu_coarse_s,cpu_point_mass_s" ;;
  *) echo "exact_flight.sh: unknown phase '$phase'" >&2; exit 2 ;;
esac
[ -s "$out" ] || echo "$header" > "$out"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# The fastest verified exact flight of an instance in the orders file, and its order.
fastest() {
  /usr/bin/python3 - "$orders" "$1" "$2" <<'PY'
import csv, sys
rows = [r for r in csv.DictReader(open(sys.argv[1])) if r["instance"] == sys.argv[2] and r["exact_verified"] == "1"]
best = min(rows, key=lambda r: float(r["exact_s"]))
print(best["exact_s"] if sys.argv[3] == "time" else best["order"])
PY
}
for k in ${INSTANCES:-$(seq 0 19)}; do
  n=$((4 + k % 4))                      # 3-6 locations and the depot
  if [ $((k / 4 % 2)) -eq 0 ]; then alt=0,0; dims=2d; else alt=2,12; dims=3d; fi
  if [ $((k / 8 % 2)) -eq 0 ]; then limits=5,2,1,1; else limits=3,1,2,1.5; fi
  if [ $((k % 2)) -eq 0 ]; then delta=0; else delta=2; fi
  name="tiny$k-$dims-n$n"
  if grep -q "^$name," "$out"; then continue; fi
  if [ "$phase" != orders ] && ! grep -q "^$name," "$orders"; then continue; fi  # not flown yet
  file="$work/$name.txt"
  "$S" generate -n "$n" --area 60x40 --altitude "$alt" --seed $((100 + k)) --out "$file" > /dev/null
  case "$phase" in
    orders) "$B" orders "$file" "$delta" "$limits" > "$work/rows"; cat "$work/rows" >> "$out" ;;
    bound) "$B" bound "$file" "$delta" "$limits" "$(fastest "$name" time)" "$seconds" >> "$out" ;;
    estimates) "$B" estimates "$file" "$delta" "$limits" > "$work/rows"; cat "$work/rows" >> "$out" ;;
    order-bound) "$B" order-bound "$file" "$delta" "$limits" "$(fastest "$name" order)" 120 >> "$out" ;;
  esac
done
