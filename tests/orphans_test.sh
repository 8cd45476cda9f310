#!/usr/bin/env bash
# Nothing an external program starts outlives the harness, and no temporary folder is left (issue #24, finding 4):
# the program leaves a child in its group, one in a session of its own (setsid) and one orphaned early, and the
# harness ends by the program's end, its deadline, SIGTERM / SIGINT / SIGHUP, SIGKILL; a sweep by its trial timeout,
# SIGTERM and SIGKILL. A program that floods its output is stopped at the file-size cap, one that writes many files
# at the cap of what it writes in all.
# Usage: orphans_test.sh SURVPLAN INSTANCE WORKDIR
set -euo pipefail
survplan=$(realpath "$1") instance=$(realpath "$2") work=$3
rm -rf "$work" && mkdir -p "$work/tmp"
work=$(realpath "$work")
export TMPDIR=$work/tmp
fail() { echo "FAIL: $*" >&2; exit 1; }

# e.sh TAG [exit]: three sleeps named by TAG (sleep 9TAG1 ...), then it waits, or exits at once with "exit".
cat > "$work/e.sh" <<'EOF'
#!/usr/bin/env bash
tag=$1
sleep "9${tag}1" &
setsid sleep "9${tag}2" &
(sleep "9${tag}3" &) # orphaned at once
[ "${2:-}" = exit ] && exit 0
wait
EOF
chmod +x "$work/e.sh"

# Waits up to 5 s for every sleep of TAG and every temporary folder to be gone.
none_left() {
  local tag=$1 what=$2
  for _ in $(seq 100); do
    if ! pgrep -f "^sleep 9${tag}[123]\$" > /dev/null && [ -z "$(ls -A "$TMPDIR")" ]; then return 0; fi
    sleep 0.05
  done
  pgrep -af "^sleep 9${tag}[123]\$" >&2 || true
  ls -A "$TMPDIR" >&2
  pkill -f "^sleep 9${tag}[123]\$" || true
  rm -rf "${TMPDIR:?}"/*
  fail "$what left processes or folders behind"
}

# All three sleeps of TAG are running.
wait_started() {
  local tag=$1
  for _ in $(seq 200); do
    [ "$(pgrep -fc "^sleep 9${tag}[123]\$" || true)" -eq 3 ] && return 0
    sleep 0.025
  done
  fail "the program of $tag did not start its three sleeps"
}

tag=$((RANDOM % 900 + 100))
n=0
# Run in a subshell, which it replaces (so that $! of "solve ... &" is survplan's pid).
solve() { exec "$survplan" solve "$instance" --solver external --command "$work/e.sh $1 ${2:-}" --out "$work/s.json" \
  --time-limit "${3:-600}" "${@:4}"; }
sweep() { exec "$survplan" sweep "$work/e.json" --out "$work/r.csv" --quiet; }

# killed_by SIGNAL WHAT TAG COMMAND...: COMMAND started in the background, SIGNAL sent to it once TAG's three
# sleeps run; it must not exit 0, and nothing may be left.
killed_by() {
  local signal=$1 what=$2 t=$3 pid
  shift 3
  "$@" > "$work/out.txt" 2>&1 &
  pid=$!
  wait_started "$t"
  kill -"$signal" "$pid"
  wait "$pid" 2>/dev/null && fail "SIG$signal to $what: exit 0"
  none_left "$t" "SIG$signal to $what"
}

# The program ends by itself (nothing written: exit 1), leaving its three sleeps.
n=$((n + 1)); t="$tag$n"
if (solve "$t" exit) > "$work/out.txt" 2>&1; then fail "a program that writes nothing gave exit 0"; fi
none_left "$t" "a program that ended"

# The deadline.
n=$((n + 1)); t="$tag$n"
if (solve "$t" "" 1) > "$work/out.txt" 2>&1; then fail "a program past its deadline gave exit 0"; fi
grep -q "time limit" "$work/out.txt" || fail "the deadline's message: $(cat "$work/out.txt")"
none_left "$t" "the deadline"

# The signals, each to the harness alone.
for signal in TERM INT HUP KILL; do
  n=$((n + 1)); t="$tag$n"
  killed_by "$signal" solve "$t" solve "$t"
done

# A sweep: the trial timeout, then SIGTERM and SIGKILL of the sweep.
experiment() {
  cat > "$work/e.json" <<EOF
{"name": "orphans", "trials": 1, "instances": ["$instance"], "grid": {"delta": [2.5]},
 "trial_timeout_s": $2, "solvers": [{"solver": "external", "config": "e", "command": ["$work/e.sh", "$1"]}]}
EOF
}
n=$((n + 1)); t="$tag$n"
experiment "$t" 2
rm -f "$work/r.csv"
"$survplan" sweep "$work/e.json" --out "$work/r.csv" --quiet > "$work/out.txt" 2>&1 || true
grep -q "trial timeout" "$work/r.csv" || fail "the trial timeout is not in the row: $(cat "$work/r.csv")"
none_left "$t" "the sweep's trial timeout"
for signal in TERM KILL; do
  n=$((n + 1)); t="$tag$n"
  experiment "$t" 600
  rm -f "$work/r.csv"
  killed_by "$signal" "the sweep" "$t" sweep
done

# A program that floods its log is killed at the cap (256 MiB), and says so.
if "$survplan" solve "$instance" --solver external --command "yes" --out "$work/s.json" --time-limit 60 \
  > "$work/out.txt" 2>&1; then fail "yes gave exit 0"; fi
# Two caps race here, both right: the log's own size limit, or the guard's on all the program writes (it polls
# every 50 ms, and on a loaded machine the flood reaches 256 MiB in all before the file limit stops it).
grep -qE "File size limit exceeded|wrote more than 256 MiB" "$work/out.txt" || fail "the flood's message: $(cat "$work/out.txt")"
none_left "yes" "the flood"
# Four files of 100 MB each, in the caller's folder, stay under the cap of one file; the cap of 256 MiB on all the
# program writes stops it (issue #35: they wrote 801 MB).
cat > "$work/f.sh" <<'EOF'
#!/usr/bin/env bash
for k in 1 2 3 4; do head -c 100000000 /dev/zero > "part$k" || exit 9; done
sleep 30
EOF
chmod +x "$work/f.sh"
start=$(date +%s%N)
if (cd "$work" && exec "$survplan" solve "$instance" --solver external --command "$work/f.sh" --out "$work/s.json" \
  --time-limit 60 > "$work/out.txt" 2>&1); then fail "the four files gave exit 0"; fi
took=$((($(date +%s%N) - start) / 1000000))
grep -q "wrote more than 256 MiB; they were killed" "$work/out.txt" || fail "the write cap: $(cat "$work/out.txt")"
[ "$took" -lt 20000 ] || fail "the write cap took $took ms to stop the program"
rm -f "$work"/part[1-4]
none_left "yes" "the four files"
# Issue #35, finding 3: a program that kills its guard, then lingers. Its sleeps must not outlive the solve.
cat > "$work/k.sh" <<'EOF'
#!/usr/bin/env bash
tag=$1
setsid sleep "9${tag}1" &
sleep "9${tag}3" &
sleep 0.3
kill -KILL $PPID 2> /dev/null
sleep "9${tag}2"
EOF
chmod +x "$work/k.sh"
n=$((n + 1)); t="$tag$n"
"$survplan" solve "$instance" --solver external --command "$work/k.sh $t" --out "$work/s.json" --time-limit 3 \
  > "$work/out.txt" 2>&1 || true
none_left "$t" "a program that sends SIGKILL to its guard"
# Issue #35, finding 6: a program that stops its guard (SIGSTOP): the deadline of 2 s still holds, within 3.5 s.
cat > "$work/p.sh" <<'EOF'
#!/usr/bin/env bash
tag=$1
sleep "9${tag}1" &
setsid sleep "9${tag}2" &
kill -STOP $PPID 2> /dev/null
sleep "9${tag}3"
EOF
chmod +x "$work/p.sh"
n=$((n + 1)); t="$tag$n"
start=$(date +%s%N)
"$survplan" solve "$instance" --solver external --command "$work/p.sh $t" --out "$work/s.json" --time-limit 2 \
  > "$work/out.txt" 2>&1 || true
elapsed_ms=$((($(date +%s%N) - start) / 1000000))
[ "$elapsed_ms" -lt 3500 ] || fail "a program that stops its guard held a 2-s solve for $elapsed_ms ms"
none_left "$t" "a program that stops its guard"
# Issue #35, finding 2: a guard whose PARENT is not its parent removes nothing, whatever FOLDER names.
guard=$(dirname "$survplan")/survplan-guard
mkdir -p "$work/keep" && echo precious > "$work/keep/file"
"$guard" 1 "$work/keep" -- echo hello > /dev/null 2>&1 || true
[ -f "$work/keep/file" ] || fail "survplan-guard 1 DIR removed DIR"
n=$((n + 1))
echo "orphans: $n ways to end, none left anything behind"
