#!/usr/bin/env bash
# Re-creates the generated instances of the paper's 3D experiments (Sec. IV) with their recorded seeds.
# usage: instances/generate.sh [path/to/survplan]  (default build/release/app/survplan)
set -euo pipefail
cd "$(dirname "$0")/.."
survplan=${1:-build/release/app/survplan}
mkdir -p instances/3d
# Random 2D bases with the density of paper22-2d (22 locations in about 80 m x 50 m).
"$survplan" generate -n 50 --area 120x75 --altitude 5,5 --seed 50 --out instances/random50-2d.txt
"$survplan" generate -n 100 --area 170x105 --altitude 5,5 --seed 100 --out instances/random100-2d.txt
for high in 10 15 20; do
  for seed in 1 2 3 4 5 6 7 8 9 10; do
    "$survplan" generate --from instances/paper22-2d.txt --altitude "5,$high" --seed "$seed" \
      --out "instances/3d/paper22-z5-$high-s$seed.txt"
  done
  "$survplan" generate --from instances/random50-2d.txt --altitude "5,$high" --seed "$high" \
    --out "instances/3d/random50-z5-$high.txt"
  "$survplan" generate --from instances/random100-2d.txt --altitude "5,$high" --seed "$high" \
    --out "instances/3d/random100-z5-$high.txt"
done
# The scaling experiment's instances (bench/experiments/scale.json): 22 locations per 100 m x 60 m, the density
# the issue on large missions measured with, n = 22 ... 2000.
mkdir -p instances/scale
for spec in 22:100x60 50:151x90 100:213x128 200:302x181 500:477x286 1000:674x405 2000:953x572; do
  "$survplan" generate -n "${spec%%:*}" --area "${spec#*:}" --seed 1 --out "instances/scale/random${spec%%:*}-2d.txt"
done
