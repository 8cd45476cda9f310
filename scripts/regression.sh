#!/usr/bin/env bash
# The CI regression check: the headline sweep (paper22-2d, delta 0/2.5/5, rho 5, 5 seeds, memetic 2 s) must be
# feasible everywhere and no solver's mean TTE may be more than 2 % above results/thresholds.csv; the memetic
# algorithm, whose 2-s runs find less on a loaded machine, no more than 5 % above results/thresholds-timed.csv.
# Usage: scripts/regression.sh [survplan binary]
set -euo pipefail
cd "$(dirname "$0")/.."
survplan=${1:-build/release/app/survplan}
out=build/regression
rm -rf "$out" && mkdir -p "$out"
"$survplan" sweep bench/experiments/headline.json --out "$out/headline.csv" --jobs 2 --quiet
"$survplan" summary "$out/headline.csv" --thresholds results/thresholds.csv --tolerance 0.02
# The table again is noise: only the verdict, unless it fails.
if ! "$survplan" summary "$out/headline.csv" --thresholds results/thresholds-timed.csv --tolerance 0.05 \
    > "$out/timed.txt" 2>&1; then
  cat "$out/timed.txt"
  exit 1
fi
tail -n 1 "$out/timed.txt"
