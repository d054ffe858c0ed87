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
# Video → angles (issue 4): on a generated 1080p campaign with the manifest's
# pivot removed (so it is fitted), `windbob run --until kinematics` beside
# `ffmpeg -f null` over the same videos, then θ and pivot against truth.
if [[ -x "$build/bin/windbob-synth" && -x "$build/bin/windbob-track" ]]; then
  echo "== video to angles"
  work=$(mktemp -d)
  trap 'rm -rf "$work"' EXIT
  "$build/bin/windbob-synth" --out "$work/c" --duration-s "${WINDBOB_BENCH_DURATION_S:-20}" >/dev/null 2>&1
  jq 'del(.camera.pivot_px)' "$work/c/manifest.json" >"$work/m.json" && mv "$work/m.json" "$work/c/manifest.json"
  t0=$(date +%s.%N)
  for v in "$work"/c/*.mp4; do ffmpeg -v error -i "$v" -f null -; done
  t1=$(date +%s.%N)
  "$build/bin/windbob" run "$work/c/manifest.json" --store "$work/s.sqlite" --until kinematics \
    --plain --jobs "$(nproc)" 2>"$work/run.log" || { tail -20 "$work/run.log"; }
  t2=$(date +%s.%N)
  awk -v a="$t0" -v b="$t1" -v c="$t2" 'BEGIN { printf "ffmpeg -f null %.2f s, windbob run (decode, track, kinematics) %.2f s: %.2fx (target <= 1.3x)\n", b - a, c - b, (c - b) / (b - a) }'
  "$build/bin/windbob_angle_accuracy" "$work/s.sqlite" "$work/c/truth.json"
  echo "targets: rms_deg <= 0.02 (wind), <= 0.05 (free swing); pivot_px <= 1; theta% >= 99.5; on_occl = 0"
fi

# The slow suites (hidden-effect diagnosis on full campaigns) are labelled 'slow'.
ctest --test-dir "$build" --output-on-failure -L slow
