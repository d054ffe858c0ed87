#!/usr/bin/env bash
# Benchmarks: speed and memory targets, measured side by side in one run.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
build=${WINDBOB_BUILD_DIR:-build}
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$build" -j "$(nproc)"
shopt -s nullglob
for b in "$build"/bin/*_bench; do
  echo "== $(basename "$b")"
  "$b" --benchmark_min_time=0.2
done
# The slow suites (hidden-effect diagnosis on full campaigns) are labelled 'slow'.
ctest --test-dir "$build" --output-on-failure -L slow
