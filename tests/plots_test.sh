#!/usr/bin/env bash
# Every figure script runs on a sweep's CSV and its kept solutions and writes a PNG and a PDF.
# Usage: plots_test.sh SURVPLAN EXPERIMENT WORKDIR
set -euo pipefail
survplan=$1 experiment=$2 work=$3
plots=$(cd "$(dirname "$0")/../plots" && pwd)
rm -rf "$work" && mkdir -p "$work"
"$survplan" sweep "$experiment" --out "$work/r.csv" --jobs 2 --quiet
py=/usr/bin/python3
before=$(cat "$work"/r-solutions/*/*.json | md5sum)
"$survplan" export "$plots/../examples/paper22-field.json" --format geojson --step 0.5 --out "$work/field.geojson" > /dev/null
# The scripts read data only: no survplan on the PATH, and the sweep's folder is all they get besides instances.
export PATH=/usr/bin:/bin
$py "$plots/fig5_rho.py" "$work/r.csv" "$work/figs" > /dev/null
$py "$plots/fig6_delta.py" "$work/r.csv" "$work/figs" > /dev/null
$py "$plots/fig7_best.py" "$work/r.csv" "$work/figs" --deltas 0 2.5 > /dev/null
$py "$plots/fig8_altitude.py" "$work/r.csv" "$work/figs" > /dev/null
$py "$plots/fig9_best3d.py" "$work/r.csv" "$work/figs" > /dev/null
$py "$plots/fig10_profiles.py" "$work/r.csv" "$work/figs" > /dev/null
$py "$plots/field.py" "$work/field.geojson" "$work/figs/field.png"
[ -s "$work/figs/field.png" ] || { echo "FAIL: field.png not written" >&2; exit 1; }
for f in fig5-rho fig6-delta fig7-best fig8-altitude fig9-best3d fig10-profiles; do
  for ext in png pdf; do
    [ -s "$work/figs/$f.$ext" ] || { echo "FAIL: $f.$ext not written" >&2; exit 1; }
  done
done
# The figure scripts only read.
[ "$(cat "$work"/r-solutions/*/*.json | md5sum)" = "$before" ] || { echo "FAIL: a kept solution changed" >&2; exit 1; }
echo "ok: six figures as PNG and PDF, and a mission on its map"
