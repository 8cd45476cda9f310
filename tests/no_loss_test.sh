#!/usr/bin/env bash
# Nothing is lost: a kill at any moment of `survplan evaluate` leaves the solution file whole (old or new, never
# truncated); two sweeps on one results file never both run (the second exits 2 naming the first's pid); merge
# refuses a row whose number is not one.
# Usage: no_loss_test.sh SURVPLAN INSTANCE EXPERIMENT WORKDIR
set -euo pipefail
survplan=$1 instance=$2 experiment=$3 work=$4
rm -rf "$work" && mkdir -p "$work"

# A long tour makes a large solution file and a write that takes a while.
"$survplan" generate -n 400 --area 400x240 --seed 3 --out "$work/big.txt" > /dev/null
"$survplan" solve "$work/big.txt" --solver aa --delta 1 --out "$work/big.json" > /dev/null
size=$(stat -c %s "$work/big.json")
for i in $(seq 1 30); do
  "$survplan" evaluate "$work/big.json" --samples 400 > /dev/null 2>&1 &
  pid=$!
  sleep "0.0$((RANDOM % 10))"
  kill -KILL "$pid" 2>/dev/null || true
  wait "$pid" 2>/dev/null || true
  /usr/bin/python3 -c "import json, sys; json.load(open(sys.argv[1]))" "$work/big.json" \
    || { echo "FAIL: kill $i left $work/big.json unreadable ($(stat -c %s "$work/big.json") bytes, was $size)" >&2; exit 1; }
done
if ls "$work"/.big.json.* > /dev/null 2>&1; then
  echo "note: a killed write leaves its temporary file behind: $(ls "$work"/.big.json.*)"
fi
echo "ok: 30 kills of evaluate, the solution file always whole"

# Two sweeps on one file: the second is refused while the first holds the lock.
"$survplan" sweep "$experiment" --out "$work/r.csv" --jobs 1 --quiet &
first=$!
while [ ! -f "$work/r.csv.lock" ]; do sleep 0.01; done
set +e
message=$("$survplan" sweep "$experiment" --out "$work/r.csv" --resume --quiet 2>&1)
code=$?
set -e
wait "$first"
[ "$code" -eq 2 ] || { echo "FAIL: a second sweep on the same file exited $code: $message" >&2; exit 1; }
echo "$message" | grep -q "another sweep (pid $first) is writing it" || { echo "FAIL: $message" >&2; exit 1; }
rows=$(($(wc -l < "$work/r.csv") - 1))
total=$("$survplan" sweep "$experiment" --list | sed -n 's/.*: \([0-9]*\) trials.*/\1/p')
[ "$rows" -eq "$total" ] || { echo "FAIL: $rows rows for $total trials" >&2; exit 1; }
[ ! -e "$work/r.csv.lock" ] || { echo "FAIL: the lock file outlived the sweep" >&2; exit 1; }
echo "ok: a second sweep on a file in use is refused; $rows rows for $total trials"

# merge refuses a number that is not one, naming file, line and column.
/usr/bin/python3 - "$work/r.csv" "$work/bad.csv" <<'PY'
import csv, sys
rows = list(csv.reader(open(sys.argv[1], newline="")))
header = rows[0]
rows[1][header.index("tte_s")] = "abc"
csv.writer(open(sys.argv[2], "w", newline=""), lineterminator="\n").writerows(rows)
PY
set +e
message=$("$survplan" merge "$work/bad.csv" --out "$work/m.csv" 2>&1)
code=$?
set -e
[ "$code" -eq 2 ] && echo "$message" | grep -q "bad.csv:2: column tte_s: expected a finite number, got 'abc'" \
  || { echo "FAIL: merge of a bad number: exit $code: $message" >&2; exit 1; }
[ ! -e "$work/m.csv" ] || { echo "FAIL: merge wrote a file from bad input" >&2; exit 1; }
echo "ok: merge refuses a bad number"
