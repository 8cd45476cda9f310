#!/usr/bin/env bash
# The close-enough TSP heuristic on the benchmark of instances/cetsp (read in the plane), 5 seeds each, one core per
# run, two runs at a time, SECONDS each (60 by default: issue #25's limit up to 200 disks, a fifth of its 300 s
# for team3_300 and bonus1000).
#   bench/cetsp_search.sh OUT.csv [SECONDS] [BENCH]
# CETSP_ONLY="name:best ..." runs those instead of the eight, CETSP_MORE adds them, CETSP_SEEDS="1 2" sets the seeds.
# Columns: instance,seed,length,best_known,gap_pct,s_within_0.5pct,s_within_0.1pct,s_to_best,iterations,vertices,implied
# (-1: never within). docs/bounds.md section 4 has the table.
set -euo pipefail
out=${1:?usage: bench/cetsp_search.sh OUT.csv [SECONDS] [BENCH]}
seconds=${2:-60}
bench=${3:-build/release/bench/survplan_bench_cetsp}
here=$(cd "$(dirname "$0")/.." && pwd)
# Best-known planar lengths (instances/README.md; ../shared/cetsp/README.md); bonus1000: Birgin, Ertel & Matos 2026.
runs=()
for entry in ${CETSP_ONLY:-concentricCircles1:53.158 rotatingDiamonds1:32.389 bubbles1:349.135 concentricCircles5:632.977 \
  team1_100:307.337 team2_200:246.683 team3_300:461.889 bonus1000:375.664} ${CETSP_MORE:-}; do
  name=${entry%%:*} best=${entry##*:}
  for seed in ${CETSP_SEEDS:-1 2 3 4 5}; do runs+=("$here/instances/cetsp/$name.txt $best $seed $seconds"); done
done
echo "instance,seed,length,best_known,gap_pct,s_within_0.5pct,s_within_0.1pct,s_to_best,iterations,vertices,implied" > "$out.part"
printf '%s\n' "${runs[@]}" | xargs -P 2 -L 1 "$bench" >> "$out.part"
mv "$out.part" "$out"
