#!/usr/bin/env bash
# Benchmarks and the full-scale targets: speed beside `ffmpeg -f null`, and
# every accuracy target on the 60 s 1080p default campaign, then the slow
# suites. Every part runs; the exit status is non-zero when any part failed or
# any target was missed, and the summary at the end says which.
set -uo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh || exit 1
build=${WINDBOB_BUILD_DIR:-build}
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release >/dev/null || exit 1
cmake --build "$build" -j "$(nproc)" || exit 1

failed=()
# part NAME COMMAND...: runs one part, remembers it when it fails.
part() {
  local name=$1
  shift
  echo "== $name"
  if ! "$@"; then
    echo "!! $name FAILED"
    failed+=("$name")
    return 1
  fi
}

shopt -s nullglob
for b in "$build"/bin/*_bench; do
  part "$(basename "$b")" "$b" --benchmark_min_time=0.2
done

# The simulator page's frame time in headless Chromium (web/test/web_bench.sh).
if [[ "${WINDBOB_NO_WEB:-0}" != 1 ]]; then
  part "simulator page: build" scripts/web.sh "$build" &&
    part "simulator page: frame time" web/test/web_bench.sh "$build"
fi

# Video → angles on the default 1080p campaign (60 s runs; shorter ones with
# WINDBOB_BENCH_DURATION_S): `windbob run --until kinematics` beside
# `ffmpeg -f null` over the same videos, θ and detections against truth with the
# manifest's pivot; then every stage with the pivot fitted to the free swing,
# and every target (θ, detections, pivot, C_d, EKF) against truth.
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
speed() {
  local t0 t1 t2
  t0=$(date +%s.%N)
  for v in "$work"/c/*.mp4; do ffmpeg -v error -i "$v" -f null - || return 1; done
  t1=$(date +%s.%N)
  "$build/bin/windbob" run "$work/c/manifest.json" --store "$work/s.sqlite" --until kinematics \
    --plain --jobs "$(nproc)" 2>"$work/run.log" || { tail -20 "$work/run.log"; return 1; }
  t2=$(date +%s.%N)
  awk -v a="$t0" -v b="$t1" -v c="$t2" 'BEGIN {
    r = (c - b) / (b - a)
    printf "ffmpeg -f null %.2f s, windbob run (decode, track, kinematics) %.2f s: %.2fx (target <= 1.3x)\n", b - a, c - b, r
    exit (r > 1.3) }'
}
fitted_pivot_campaign() {
  jq 'del(.camera.pivot_px)' "$work/c/manifest.json" >"$work/c/manifest_fit.json" || return 1
  "$build/bin/windbob" run "$work/c/manifest_fit.json" --store "$work/s_fit.sqlite" --plain \
    --jobs "$(nproc)" 2>"$work/run_fit.log" || { tail -20 "$work/run_fit.log"; return 1; }
  "$build/bin/windbob_angle_accuracy" "$work/s_fit.sqlite" "$work/c/truth.json" --wind --check
}
# Track's peak memory on the default campaign's t70 against the same run cut
# to 10 s: a tracker that keeps nothing per frame but its detections stays
# flat (fails above 1.5x).
track_memory_ratio() {
  local spec="$work/short.json" long short
  echo '{"duration_s": 10, "runs": [{"id": "free", "kind": "free_swing", "theta0_deg": 84},
        {"id": "t70", "kind": "wind", "throttle_pct": 70, "wind_m_s": 6.70}]}' >"$spec"
  "$build/bin/windbob-synth" "$spec" --out "$work/c10" >/dev/null 2>&1 || return 1
  "$build/bin/windbob" run "$work/c10/manifest.json" --store "$work/s10.sqlite" --until track \
    --plain 2>"$work/run10.log" || { tail -20 "$work/run10.log"; return 1; }
  long=$(/usr/bin/time -f "%M" "$build/bin/windbob-track" --store "$work/s_fit.sqlite" --run t70 \
    --force 2>&1 >/dev/null | tail -1)
  short=$(/usr/bin/time -f "%M" "$build/bin/windbob-track" --store "$work/s10.sqlite" --run t70 \
    --force 2>&1 >/dev/null | tail -1)
  awk -v l="$long" -v s="$short" -v d="${WINDBOB_BENCH_DURATION_S:-60}" 'BEGIN {
    printf "track t70 peak RSS: %.1f MB over %g s, %.1f MB over 10 s: %.2fx (target <= 1.5x)\n",
      l / 1024, d, s / 1024, l / s
    exit (l / s > 1.5) }'
}
if part "default campaign (windbob-synth)" "$build/bin/windbob-synth" --out "$work/c" \
  --duration-s "${WINDBOB_BENCH_DURATION_S:-60}"; then
  part "video to angles: speed" speed
  part "video to angles: targets, pivot from the manifest" \
    "$build/bin/windbob_angle_accuracy" "$work/s.sqlite" "$work/c/truth.json" --check
  part "every target, pivot fitted to the free swing" fitted_pivot_campaign
  part "peak memory per stage (t70)" scripts/stage_memory.sh "$build" "$work/s_fit.sqlite" t70
  part "track memory flat over a run: 60 s against 10 s" track_memory_ratio
fi

# Truth × verdict of the discrepancy workflow over single effects, pairs and the
# null case, two seeds, half and full scale (a long part: a day on 2 cores;
# WINDBOB_CONFUSION_ARGS="--quick" or e.g. "--scales 0.5 --pairs some" for less).
# shellcheck disable=SC2086
part "discrepancy: truth x verdict" scripts/confusion.sh --build "$build" --jobs "$(nproc)" ${WINDBOB_CONFUSION_ARGS:-}

# A real recording, when one is named: WINDBOB_REAL_MANIFEST (a free swing's
# manifest) and WINDBOB_REAL_PERIOD_S (its period measured by hand).
if [[ -n ${WINDBOB_REAL_MANIFEST:-} && -f ${WINDBOB_REAL_MANIFEST} ]]; then
  part "real recording" scripts/real_swing_check.sh "$WINDBOB_REAL_MANIFEST" "${WINDBOB_REAL_PERIOD_S:-}"
else
  echo "== real recording: skipped (set WINDBOB_REAL_MANIFEST to a free swing's manifest; '${WINDBOB_REAL_MANIFEST:-}' is absent)"
fi

# The CI tests under AddressSanitizer and UndefinedBehaviorSanitizer (own build dir).
part "sanitizers: ctest -LE slow under ASan + UBSan" scripts/sanitize.sh

# The slow suites (hidden-effect diagnosis on full campaigns) are labelled 'slow'.
part "ctest -L slow" ctest --test-dir "$build" --output-on-failure -L slow

echo
if ((${#failed[@]})); then
  echo "bench: ${#failed[@]} part(s) failed:"
  printf '  %s\n' "${failed[@]}"
  exit 1
fi
echo "bench: every part passed, every target met"
