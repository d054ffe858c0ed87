#!/usr/bin/env bash
# The demo: set up, build, and run windbob end to end on the default synthetic
# campaign: every stage, the discrepancy workflow and the report; the last line
# is the path of the report's index.html.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
build=${WINDBOB_BUILD_DIR:-build}
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$build" -j "$(nproc)"
bin="$build/bin"
out=${WINDBOB_DEMO_DIR:-demo}
mkdir -p "$out"

echo "== the model: the paper's Fig. 7 scenario (at rest, wind 4.35 m/s)"
"$bin/windbob-simulate" --preset fig7 --out "$out/fig7.csv"
awk -F, 'NR > 1 && ($1 * 100) % 500 == 0 { printf "  t = %5.1f s   theta = %.4f rad\n", $1, $5 }' "$out/fig7.csv"

if [[ ! -x "$bin/windbob-synth" ]]; then
  echo "next: the synthetic campaign generator (windbob-synth) is not built yet"
  exit 0
fi
# A campaign already made is kept (rendering it costs minutes); set
# WINDBOB_DEMO_REGENERATE=1 to make it anew.
if [[ -f "$out/campaign/manifest.json" && -z "${WINDBOB_DEMO_REGENERATE:-}" ]]; then
  echo "== synthetic campaign: reusing $out/campaign (WINDBOB_DEMO_REGENERATE=1 to remake it)"
else
  echo "== synthetic campaign"
  rm -rf "$out/campaign"
  "$bin/windbob-synth" --out "$out/campaign" ${WINDBOB_DEMO_SYNTH_ARGS:-}
fi

if [[ ! -x "$bin/windbob" ]]; then
  echo "next: the campaign driver (windbob run) is not built yet"
  exit 0
fi
echo "== windbob run (every stage, the discrepancy workflow, the report)"
"$bin/windbob" run "$out/campaign/manifest.json" --jobs "$(nproc)" --diagnose

# windbob run ends with the report beside the store (<campaign>_report/).
echo "== report (figures, tables and CSV exports; open in a browser)"
for index in "$out"/campaign/*_report/index.html; do
  if [[ -f "$index" ]]; then realpath "$index"; fi
done
