#!/usr/bin/env bash
# Draws the paper's Figs. 5-10 as PNG and PDF from the sweep CSVs and the files they keep (solutions, their
# trajectories and sampled paths): data only, no program runs.
# Usage: plots/figures.sh [RESULTS_DIR] [OUT_DIR]   (defaults: results results/figures)
set -euo pipefail
cd "$(dirname "$0")/.."
results=${1:-results}
out=${2:-$results/figures}
py=/usr/bin/python3  # Debian's, with matplotlib and numpy
for f in fig5-rho fig6-delta fig8-altitude; do
  [ -f "$results/$f.csv" ] || { echo "figures.sh: $results/$f.csv is missing (bench/reference_run.sh makes it)" >&2; exit 2; }
done
$py plots/fig5_rho.py "$results/fig5-rho.csv" "$out"
$py plots/fig6_delta.py "$results/fig6-delta.csv" "$out"
$py plots/fig7_best.py "$results/fig6-delta.csv" "$out"
$py plots/fig8_altitude.py "$results/fig8-altitude.csv" "$out"
$py plots/fig9_best3d.py "$results/fig8-altitude.csv" "$out"
$py plots/fig10_profiles.py "$results/fig8-altitude.csv" "$out"
# Beyond the paper: every solver's distance to the certified bounds (docs/bounds.md).
[ -f "$results/fig6-delta-bounds.csv" ] && $py plots/gap.py "$results/fig6-delta.csv" "$out"
[ -f "$results/refine.csv" ] && $py plots/refine.py "$results/refine.csv" "$out"
# Large missions (docs/performance.md).
[ -f "$results/scale.csv" ] && $py plots/scale.py "$results/scale.csv" "$out"
# The example Python planner, an external solver, next to SOM-Bezier (docs/python.md).
if [ -f "$results/python-example.csv" ]; then
  $py plots/fig6_delta.py "$results/python-example.csv" "$out" --name python-example
fi
# Teams of vehicles (docs/team.md).
[ -f "$results/team.csv" ] && $py plots/team.py "$results/team.csv" "$out"
[ -f "$results/team-3depots.csv" ] && $py plots/team_plan.py "$results/team-3depots.csv" "$out"
# The tiny set: the exact flight and the bound over all orders per instance (issue #37).
[ -f "$results/exact-flight-instances.csv" ] && $py plots/tiny_set.py "$results/exact-flight-orders.csv" "$results/exact-flight-instances.csv" "$out"
# Quality against time, from the traced sweep (issue #38).
[ -f "$results/quality-time.csv" ] && $py plots/quality_time.py "$results/quality-time.csv" "$out"
exit 0
