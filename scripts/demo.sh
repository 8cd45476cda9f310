#!/usr/bin/env bash
# The main job: install what is missing, build, then run the headline comparison on the paper's 22-location
# instance (every solver, delta 0, 2.5 and 5 m, 5 seeds; about half a minute on 2 cores) and print its table.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup-debian.sh
scripts/build.sh release
survplan=build/release/app/survplan
work=$(mktemp -d)
"$survplan" sweep bench/experiments/headline.json --out "$work/headline.csv"
"$survplan" summary "$work/headline.csv"
echo "demo: one row per trial in $work/headline.csv (columns in results/README.md)"
