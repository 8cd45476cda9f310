#!/usr/bin/env bash
# Builds the libFuzzer targets (clang 14, ASan and UBSan) and runs each on its committed corpus.
# Usage: scripts/fuzz.sh [SECONDS per target, default 20] [RUNS per target, default unlimited]
# With FUZZ_BUILD=DIR the targets come from that configured build (scripts/build.sh sanitize makes one with them:
# scripts/test.sh uses build/sanitize); without it, a build of its own in build/fuzz.
# Every input that ever failed goes into tests/fuzz/corpus/<target>/ as a regression (docs/reliability.md). The
# timeout is 3 s: ASan and UBSan make the code 5-15 times slower than a release build, where no corpus input takes
# 0.1 s.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-20}
runs=${2:--1}
jobs=$(nproc 2>/dev/null || echo 2)
build=${FUZZ_BUILD:-build/fuzz}
if [ -z "${FUZZ_BUILD:-}" ]; then
  flags="-fsanitize=address,undefined -fno-sanitize-recover=all -fsanitize=fuzzer-no-link -fno-omit-frame-pointer -g -O1"
  CC=clang-14 CXX=clang++-14 cmake -S . -B build/fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSURVPLAN_FUZZ=ON \
    -DSURVPLAN_BUILD_TESTS=OFF -DSURVPLAN_BUILD_BENCHMARKS=OFF -DSURVPLAN_PYTHON=OFF -DCMAKE_CXX_FLAGS="$flags" \
    -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" > /dev/null
fi
cmake --build "$build" -j "$jobs" --target fuzz_instance fuzz_solution fuzz_experiment fuzz_results
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
targets=${FUZZ_TARGETS:-instance solution experiment results}
for target in $targets; do
  work=build/fuzz/corpus-$target
  mkdir -p "$work"
  rm -f build/fuzz/crash-$target-* build/fuzz/timeout-$target-* build/fuzz/oom-$target-*
  echo "fuzz: $target for ${seconds} s"
  "$build"/tests/fuzz/fuzz_$target "$work" "tests/fuzz/corpus/$target" -dict=tests/fuzz/survplan.dict \
    -max_total_time="$seconds" -runs="$runs" -timeout=3 -rss_limit_mb=2048 -max_len=8192 \
    -artifact_prefix="build/fuzz/crash-$target-" -print_final_stats=1 2>&1 | grep -E "^stat::number|^stat::average|DONE|INITED|ERROR|SUMMARY" || true
  if ls build/fuzz/crash-$target-* > /dev/null 2>&1; then
    echo "fuzz: $target found an input that fails: $(ls build/fuzz/crash-$target-*)" >&2
    exit 1
  fi
done
echo "fuzz: no finding"
