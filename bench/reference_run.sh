#!/usr/bin/env bash
# The committed reference run: the paper's three experiments into results/, two trials at a time.
# Resumable: run it again after an interruption and it continues where it stopped.
# Usage: bench/reference_run.sh [survplan binary] [jobs]
set -euo pipefail
cd "$(dirname "$0")/.."
survplan=${1:-build/release/app/survplan}
jobs=${2:-2}
mkdir -p results
run() {  # experiment-file results-name
  local start=$SECONDS
  "$survplan" sweep "bench/experiments/$1.json" --out "results/$2.csv" --jobs "$jobs" --resume
  echo "$2: $((SECONDS - start)) s wall with --jobs $jobs on $(hostname) ($(nproc) cores)" | tee -a results/timings.txt
}
run fig6-delta fig6-delta
run fig8-altitude fig8-altitude
run fig5-rho-budget fig5-rho
