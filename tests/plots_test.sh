#!/usr/bin/env bash
# Every figure script runs on a sweep's CSV and its kept solutions and writes a PNG and a PDF.
# Usage: plots_test.sh SURVPLAN EXPERIMENT WORKDIR
set -euo pipefail
survplan=$1 experiment=$2 work=$3
plots=$(cd "$(dirname "$0")/../plots" && pwd)
rm -rf "$work" && mkdir -p "$work"
"$survplan" sweep "$experiment" --out "$work/r.csv" --jobs 2 --quiet
"$survplan" sweep "$(dirname "$experiment")/sweep-traced.json" --out "$work/traced.csv" --jobs 2 --quiet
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
# The gap figure from a bounds file beside the CSV: below every trial, with the flight-time columns at one delta
# and empty at the other (as a file written before them reads).
$py - "$work/r.csv" "$work/r-bounds.csv" <<'PY'
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
head = ("experiment,instance,n,delta,time_limit_s,length_lb_m,length_ub_m,horizontal_lb_m,tte_lb_s,"
        "tte_horizontal_lb_s,tte_vertical_lb_s,proven,nodes,seconds,version,flight_time_limit_s,flight_time_lb_s,"
        "fastest_tour_s")
with open(sys.argv[2], "w") as out:
    out.write(head + "\n")
    for (inst, d) in sorted({(r["instance"], r["delta"]) for r in rows}):
        at = [r for r in rows if (r["instance"], r["delta"]) == (inst, d) and r["feasible"] == "true"]
        t, m = min(float(r["tte_s"]) for r in at), min(float(r["length_m"]) for r in at)
        flight = f"10,{0.9 * t},{t}" if d == "0" else ",,"
        out.write(f"small,{inst},22,{d},5,{0.9 * m},{m},{0.9 * m},{0.8 * t},{0.8 * t},0,true,1,0.1,0.1.0,{flight}\n")
PY
$py "$plots/gap.py" "$work/r.csv" "$work/figs" > /dev/null
# The tiny set's figure from the committed results of bench/exact_flight.sh (data only).
$py "$plots/tiny_set.py" "$plots/../results/exact-flight-orders.csv" "$plots/../results/exact-flight-instances.csv" "$work/figs" > /dev/null
# The quality-time figure from the traces a sweep kept, and from none (markers only).
$py "$plots/quality_time.py" "$work/traced.csv" "$work/figs" > /dev/null
$py "$plots/quality_time.py" "$work/r.csv" "$work/untraced" > /dev/null
[ -s "$work/untraced/quality-time.png" ] || { echo "FAIL: quality-time.png of an untraced sweep not written" >&2; exit 1; }
[ "$(ls "$work"/traced-traces/*/*.csv | wc -l)" -eq 6 ] || { echo "FAIL: the traced sweep kept $(ls "$work"/traced-traces/*/*.csv | wc -l) traces, not 6" >&2; exit 1; }
[ -s "$work/figs/field.png" ] || { echo "FAIL: field.png not written" >&2; exit 1; }
for f in fig5-rho fig6-delta fig7-best fig8-altitude fig9-best3d fig10-profiles gap quality-time tiny-set; do
  for ext in png pdf; do
    [ -s "$work/figs/$f.$ext" ] || { echo "FAIL: $f.$ext not written" >&2; exit 1; }
  done
done
# The figure scripts only read.
[ "$(cat "$work"/r-solutions/*/*.json | md5sum)" = "$before" ] || { echo "FAIL: a kept solution changed" >&2; exit 1; }
echo "ok: nine figures as PNG and PDF, and a mission on its map"
