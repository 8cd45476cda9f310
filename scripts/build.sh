#!/usr/bin/env bash
# Configures and builds one configuration: scripts/build.sh [release|sanitize] (default release).
set -euo pipefail
cd "$(dirname "$0")/.."
config=${1:-release}
jobs=$(nproc 2>/dev/null || echo 2)
case "$config" in
  release) flags=(-DCMAKE_BUILD_TYPE=Release -DSURVPLAN_WERROR=ON) ;;
  # The sanitizer build also holds the libFuzzer targets (coverage instrumentation throughout), so that
  # scripts/fuzz.sh needs no third build of the libraries.
  sanitize) flags=(-DCMAKE_BUILD_TYPE=RelWithDebInfo -DSURVPLAN_SANITIZE=ON -DSURVPLAN_BUILD_BENCHMARKS=OFF -DSURVPLAN_PYTHON=OFF
                   -DSURVPLAN_FUZZ=ON -DCMAKE_CXX_FLAGS=-fsanitize=fuzzer-no-link) ;;
  *) echo "build: unknown configuration '$config' (release or sanitize)" >&2; exit 2 ;;
esac
# The sanitizer build uses clang 14 (as the fuzz targets do): it compiles this project in 251 s here against
# g++'s 437 s, and its tests run in 178 s against 204 s (docs/performance.md, the `bash .ci/run` row).
if [ "$config" = sanitize ]; then export CC=clang-14 CXX=clang++-14; fi
cmake -S . -B "build/$config" "${flags[@]}" >/dev/null
cmake --build "build/$config" -j "$jobs"
