#!/usr/bin/env bash
# A Dubins solver on the 24 DTSPN instances with published bounds: its tour length against the lower bound (never
# below it) and the upper bound (the gap). usage: bench/dtspn_bounds.sh SOLVER [survplan binary] [extra solve flags]
set -euo pipefail
cd "$(dirname "$0")/.."
solver=${1:?solver name}
survplan=${2:-build/release/app/survplan}
shift $(( $# >= 2 ? 2 : 1 ))
work=$(mktemp -d)
printf '%-20s %6s %10s %10s %10s %8s %s\n' instance rho lower upper length gap_ub verdict
tail -n +2 tests/data/dtspn/bounds.csv | while IFS=, read -r name rho lb ub; do
  if "$survplan" solve "tests/data/dtspn/$name.txt" --solver "$solver" --rho "$rho" --out "$work/s.json" "$@" \
      > "$work/log" 2>&1; then verdict=verified; else verdict="FAILED($?)"; fi
  /usr/bin/python3 - "$work/s.json" "$name" "$rho" "$lb" "$ub" "$verdict" <<'PY'
import json, sys
path, name, rho, lb, ub, verdict = sys.argv[1:]
length = json.load(open(path))["length_m"]
lb, ub = float(lb), float(ub)
if length < lb - 1e-6:
    verdict += " BELOW-LOWER-BOUND"
print(f"{name:<20} {float(rho):6.2f} {lb:10.4f} {ub:10.4f} {length:10.4f} {100 * (length / ub - 1):+7.2f}% {verdict}")
PY
done | tee "$work/table"
awk '{gsub("%","",$6); s+=$6; n++} END {printf "mean gap to the upper bound: %+.2f %% over %d instances\n", s/n, n}' "$work/table"
