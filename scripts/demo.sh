#!/usr/bin/env bash
# The main job: install what is missing, build, then evaluate and verify the bundled example trajectory on the
# paper's 22-location instance and print its travel time estimate.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup-debian.sh
scripts/build.sh release
survplan=build/release/app/survplan
work=$(mktemp -d)
cp instances/examples/paper22-2d-catmull-rom.json "$work/solution.json"
"$survplan" evaluate "$work/solution.json" --trajectory "$work/trajectory.csv"
"$survplan" verify instances/paper22-2d.txt "$work/solution.json" "$work/trajectory.csv"
echo "demo: solution and trajectory in $work"
