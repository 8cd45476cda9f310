#!/usr/bin/env bash
# Refine's CPU and gain (docs/bounds.md, section 5): SOM-Bezier's seeds 1-20 on paper22-2d at delta 2.5 and 5 m,
# each tour refined once; prints per delta the median and the maximum CPU of `survplan refine` alone (as it prints
# it) and the mean TTE before and after. Usage: bench/refine.sh [SURVPLAN] [INSTANCE]; REFINE_FLAGS (say
# "--step 0.4") go to every `survplan refine`.
set -euo pipefail
cd "$(dirname "$0")/.."
S=${1:-build/release/app/survplan}
I=${2:-instances/paper22-2d.txt}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
for d in 2.5 5; do
  : > "$work/lines"
  for seed in $(seq 1 20); do
    "$S" solve "$I" --delta "$d" --seed "$seed" --out "$work/s.json" > /dev/null
    "$S" refine "$work/s.json" --out "$work/r.json" --instance "$I" ${REFINE_FLAGS:-} >> "$work/lines"
    "$S" verify "$I" "$work/r.json" > /dev/null || { echo "seed $seed: the refined tour fails the verifier" >&2; exit 1; }
  done
  /usr/bin/python3 - "$d" "$work/lines" <<'PY'
import re, statistics, sys
rows = [re.search(r"TTE ([0-9.]+) s -> ([0-9.]+) s .* ([0-9.]+) s CPU", l).groups() for l in open(sys.argv[2])]
before, after, cpu = ([float(r[i]) for r in rows] for i in range(3))
print(f"delta {sys.argv[1]} m: {len(rows)} tours, TTE mean {statistics.mean(before):.2f} s -> {statistics.mean(after):.2f} s, "
      f"refine CPU median {statistics.median(cpu):.3f} s, max {max(cpu):.3f} s")
PY
done
