#!/usr/bin/env bash
# The flight-time bound over all orders (docs/bounds.md, section 8; issue #23's second target) on paper22-2d at one
# delta: order-search's seed-1 tour as the known tour, then `survplan bound --flight-time` for LIMIT seconds
# (default 1800), one core. Writes how the bound rose to OUT (CSV elapsed_s,lower_s,upper_s,nodes,open) and the
# final line to stdout. Usage: bench/flight_time_bound.sh DELTA OUT [SURVPLAN] [LIMIT]
set -euo pipefail
cd "$(dirname "$0")/.."
D=${1:?delta}
OUT=${2:?history CSV}
S=${3:-build/release/app/survplan}
LIMIT=${4:-1800}
I=instances/paper22-2d.txt
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$S" solve "$I" --delta "$D" --solver order-search --seed 1 --out "$work/tour.json" > /dev/null
"$S" verify "$I" "$work/tour.json" > /dev/null
"$S" bound "$I" --delta "$D" --flight-time --tour "$work/tour.json" --time-limit "$LIMIT" --history "$OUT" 2> /dev/null
