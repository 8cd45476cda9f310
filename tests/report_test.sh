#!/usr/bin/env bash
# The report (plots/report.py) of the committed fig6 run: written again here it must be the committed
# results/report/fig6-delta.html byte for byte (the page depends on its inputs only), and that page must pass the
# browser test (report_browser_test.js: headless Chromium, no console error, under 2 s, points and filters
# against the CSV). A report of a run without kept solutions and bounds (tests/data) must pass it too.
# Usage: report_test.sh SURVPLAN WORKDIR
set -euo pipefail
survplan=$1
work=$2
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/.." && pwd)
rm -rf "$work" && mkdir -p "$work"
py=/usr/bin/python3
"$py" "$root/plots/report.py" "$root/results/fig6-delta.csv" --out "$work/fig6-delta.html" --survplan "$survplan" > /dev/null
if ! cmp -s "$work/fig6-delta.html" "$root/results/report/fig6-delta.html"; then
  echo "report_test: FAIL results/report/fig6-delta.html is not what plots/report.py writes now; write it again:" >&2
  echo "  $py plots/report.py results/fig6-delta.csv --out results/report/fig6-delta.html" >&2
  exit 1
fi
node "$here/report_browser_test.js" "$root/results/report/fig6-delta.html" "$root/results/fig6-delta.csv"
# A second run with a different shape: rho swept, no bounds file, no kept tours.
"$py" "$root/plots/report.py" "$root/results/fig5-rho.csv" --out "$work/fig5-rho.html" --survplan "$survplan" > /dev/null
node "$here/report_browser_test.js" "$work/fig5-rho.html" "$root/results/fig5-rho.csv"
# Refused: an output over an input, a missing file.
if "$py" "$root/plots/report.py" "$work/none.csv" --out "$work/x.html" --survplan "$survplan" 2> "$work/err.txt"; then
  echo "report_test: FAIL a missing results file was accepted" >&2; exit 1
fi
grep -q "none.csv: no such results file" "$work/err.txt" || { echo "report_test: FAIL $(cat "$work/err.txt")" >&2; exit 1; }
cp "$root/results/fig5-rho.csv" "$work/in.csv"
if "$py" "$root/plots/report.py" "$work/in.csv" --out "$work/in.csv" --survplan "$survplan" 2> "$work/err.txt"; then
  echo "report_test: FAIL --out over its input was accepted" >&2; exit 1
fi
cmp -s "$work/in.csv" "$root/results/fig5-rho.csv" || { echo "report_test: FAIL the input was changed" >&2; exit 1; }
echo "report_test: the committed report is current, and both reports pass the browser test"
