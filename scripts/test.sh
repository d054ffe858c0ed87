#!/usr/bin/env bash
# Set up, configure, build and run every test. Exits non-zero on any failure.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
# Formatting first: it takes a few seconds and names each file that is off.
bash scripts/lint.sh
build=${WINDBOB_BUILD_DIR:-build}
jobs=${WINDBOB_JOBS:-$(nproc)}
# ccache (installed by setup.sh) makes a rebuild, or a second clone's build, fast.
launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release "${launcher[@]}" >/dev/null
cmake --build "$build" -j "$jobs"
# The slow hidden-effect suite is labelled 'slow' and runs from scripts/bench.sh.
ctest --test-dir "$build" --output-on-failure -j "$jobs" -LE slow "$@"
