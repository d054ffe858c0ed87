#!/usr/bin/env bash
# Frame time of the simulator page in headless Chromium: BUILD_DIR/web/index.html
# ?test=bench replays 300 frames (θ, φ and 3-D canvases) and recomputes the
# default scenario (simulation, equilibrium curve, frequencies, three estimators)
# 5 times, timing both with performance.now(). Prints the numbers; exits 1 when
# the page did not report them or a frame takes longer than 1/60 s. Real time:
# no --virtual-time-budget, under which performance.now() stands still (the
# model compiles synchronously, so the page is done by the load event).
# Usage: web_bench.sh BUILD_DIR
set -euo pipefail
page="$1/web/index.html"
[[ -f $page ]] || { echo "web_bench: $page missing: scripts/web.sh builds it"; exit 1; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
chromium --headless --no-sandbox --disable-gpu --no-first-run --disable-background-networking \
  --disable-component-update --disable-sync --window-size=1200,900 \
  --user-data-dir="$work/profile" --dump-dom "file://$(realpath "$page")?test=bench" \
  >"$work/dom.html" 2>/dev/null
line=$(grep -o '<pre id="test-bench"[^>]*>' "$work/dom.html") ||
  { echo "web_bench: the page reported no timing"; exit 1; }
get() { sed -n "s/.*data-$1=\"\([^\"]*\)\".*/\1/p" <<<"$line"; }
echo "simulator page ($(get preset), $(get samples) samples): frame $(get frame-ms) ms" \
     "(over $(get frames) frames), recompute $(get recompute-ms) ms, simulate alone $(get simulate-ms) ms"
awk -v f="$(get frame-ms)" 'BEGIN { exit !(f < 1000 / 60) }' ||
  { echo "web_bench: a frame takes longer than 1/60 s"; exit 1; }
