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
# Video → angles (issue 4), on the default 1080p campaign (60 s runs; shorter
# ones with WINDBOB_BENCH_DURATION_S): `windbob run --until kinematics` beside
# `ffmpeg -f null` over the same videos, then θ and detections against truth,
# with the manifest's pivot and again with the pivot fitted to the free swing.
if [[ -x "$build/bin/windbob-synth" && -x "$build/bin/windbob-track" ]]; then
  echo "== video to angles"
  work=$(mktemp -d)
  trap 'rm -rf "$work"' EXIT
  "$build/bin/windbob-synth" --out "$work/c" --duration-s "${WINDBOB_BENCH_DURATION_S:-60}" >/dev/null 2>&1
  t0=$(date +%s.%N)
  for v in "$work"/c/*.mp4; do ffmpeg -v error -i "$v" -f null -; done
  t1=$(date +%s.%N)
  "$build/bin/windbob" run "$work/c/manifest.json" --store "$work/s.sqlite" --until kinematics \
    --plain --jobs "$(nproc)" 2>"$work/run.log" || { tail -20 "$work/run.log"; }
  t2=$(date +%s.%N)
  awk -v a="$t0" -v b="$t1" -v c="$t2" 'BEGIN { printf "ffmpeg -f null %.2f s, windbob run (decode, track, kinematics) %.2f s: %.2fx (target <= 1.3x)\n", b - a, c - b, (c - b) / (b - a) }'
  echo "-- pivot from the manifest"
  "$build/bin/windbob_angle_accuracy" "$work/s.sqlite" "$work/c/truth.json"
  echo "-- pivot fitted to the free swing (manifest without camera.pivot_px)"
  jq 'del(.camera.pivot_px)' "$work/c/manifest.json" >"$work/c/manifest_fit.json"
  "$build/bin/windbob" run "$work/c/manifest_fit.json" --store "$work/s_fit.sqlite" --until kinematics \
    --plain --jobs "$(nproc)" 2>"$work/run_fit.log" || { tail -20 "$work/run_fit.log"; }
  "$build/bin/windbob_angle_accuracy" "$work/s_fit.sqlite" "$work/c/truth.json"
  echo "targets: rms_deg <= 0.02 (wind), <= 0.05 (free swing); pivot_px <= 1; theta% >= 99.5; on_occl = 0"
fi

# The slow suites (hidden-effect diagnosis on full campaigns) are labelled 'slow'.
ctest --test-dir "$build" --output-on-failure -L slow
