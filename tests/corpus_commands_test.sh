#!/usr/bin/env bash
# A property of the commands: for every file of the fuzz corpora (tests/fuzz/corpus/, the committed seeds and every
# input that ever failed), each command that reads such a file exits 0, 1 or 2 within 10 s: never a crash, an
# internal error (3) or a hang.
# Usage: corpus_commands_test.sh SURVPLAN CORPUS_DIR WORKDIR
set -uo pipefail
survplan=$1 corpus=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
instance=$(ls "$corpus"/instance/* | head -1)
failures=0 runs=0
check() {
  runs=$((runs + 1))
  timeout 10 "$survplan" "$@" > "$work/out.txt" 2>&1
  local code=$?
  if [ "$code" -gt 2 ]; then
    echo "FAIL: exit $code: survplan $*" >&2
    head -3 "$work/out.txt" >&2
    failures=$((failures + 1))
  fi
}
for f in "$corpus"/instance/*; do
  check solve "$f" --solver aa --delta 1 --time-limit 5
  check solve "$f" --param epochs=3 --param runs=1 --time-limit 5
  check chain "$f"
done
for f in "$corpus"/solution/*; do
  cp "$f" "$work/solution.json"
  check evaluate "$work/solution.json" --out "$work/evaluated.json"
  check verify "$instance" "$work/solution.json"
  check export "$work/solution.json"
done
for f in "$corpus"/experiment/*; do
  check sweep "$f" --list
done
for f in "$corpus"/results/*; do
  check summary "$f"
  check merge "$f" --out "$work/merged.csv"
done
echo "$runs commands on the corpus files, $failures with an exit code above 2 or a timeout"
[ "$failures" -eq 0 ]
