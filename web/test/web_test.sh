#!/usr/bin/env bash
# The simulator page in a real browser: headless Chromium opens
# BUILD_DIR/web/index.html?test=scenario from disk, the page runs every preset
# and writes its θ samples into the DOM, and check_page.js compares them with
# windbob-simulate's output for the same preset (and checks the labels).
# Usage: web_test.sh BUILD_DIR WINDBOB_SIMULATE
set -euo pipefail
if [[ "${WINDBOB_NO_WEB:-0}" == 1 ]]; then
  echo "WINDBOB_NO_WEB=1: the simulator page is not tested"
  exit 77
fi
page="$1/web/index.html"
for tool in chromium node; do
  command -v "$tool" >/dev/null || { echo "web_test: $tool is not installed (scripts/setup.sh installs it)"; exit 1; }
done
[[ -f $page ]] || { echo "web_test: $page missing: scripts/web.sh builds it"; exit 1; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
url="file://$(realpath "$page")?test=scenario"
chromium --headless --no-sandbox --disable-gpu --disable-quic --no-first-run \
  --disable-background-networking --disable-component-update --disable-sync \
  --virtual-time-budget=30000 --user-data-dir="$work/profile" --dump-dom "$url" \
  >"$work/dom.html" 2>"$work/chromium.log" || { tail -5 "$work/chromium.log"; exit 1; }
node "$(dirname "$0")/check_page.js" "$work/dom.html" "$2"
