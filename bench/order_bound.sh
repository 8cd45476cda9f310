#!/usr/bin/env bash
# The per-order flight-time bound against refine (docs/bounds.md, section 6; issue #23's first target): on
# paper22-2d at delta 2.5 and 5 m, the shortest tour's order and SOM-Bezier's seeds 1..N (default 5), each order
# refined, then bounded with `survplan bound --order` under a time limit (default 60 s). Writes CSV to stdout:
# delta,order,refined_tte_s,bound_s,gap_pct,bound_wall_s. Usage: bench/order_bound.sh [SURVPLAN] [N] [LIMIT]
set -euo pipefail
cd "$(dirname "$0")/.."
S=${1:-build/release/app/survplan}
N=${2:-5}
LIMIT=${3:-60}
I=instances/paper22-2d.txt
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
echo "delta,order,refined_tte_s,bound_s,gap_pct,bound_wall_s"
for d in 2.5 5; do
  "$S" bound "$I" --delta "$d" --out "$work/shortest.json" --time-limit 60 > /dev/null
  orders=(shortest)
  for seed in $(seq 1 "$N"); do
    "$S" solve "$I" --delta "$d" --seed "$seed" --out "$work/som$seed.json" > /dev/null
    orders+=("som$seed")
  done
  for o in "${orders[@]}"; do
    "$S" refine "$work/$o.json" --out "$work/r.json" --instance "$I" > /dev/null
    "$S" verify "$I" "$work/r.json" > /dev/null || { echo "$o: the refined tour fails the verifier" >&2; exit 1; }
    line=$("$S" bound "$I" --delta "$d" --order "$work/r.json" --time-limit "$LIMIT")
    /usr/bin/python3 - "$d" "$o" "$line" <<'PY'
import re, sys
m = re.search(r"order: ([0-9.]+) s \(its TTE ([0-9.]+) s.* ([0-9.]+) s$", sys.argv[3])
bound, tte, wall = (float(g) for g in m.groups())
print(f"{sys.argv[1]},{sys.argv[2]},{tte:.4f},{bound:.4f},{100 * (tte - bound) / tte:.2f},{wall:.1f}")
PY
  done
done
