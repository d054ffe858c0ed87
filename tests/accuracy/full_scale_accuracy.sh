#!/usr/bin/env bash
# The project's accuracy targets on a 1080p synthetic campaign, as a user runs
# it: windbob-synth, the manifest without its pivot (so the pivot is fitted to
# the free swing), `windbob run` through every stage, then every target checked
# against the generator's truth by `windbob_angle_accuracy --wind --check`,
# which exits non-zero and names the target when one is missed.
#
#   full_scale_accuracy.sh BIN_DIR [WINDBOB-SYNTH ARGS...]
#
# WINDBOB_ACCURACY_KEEP=1 keeps the work folder (its path is printed);
# WINDBOB_ACCURACY_CAMPAIGN=FOLDER takes a kept campaign instead of generating.
set -euo pipefail
bin=$1
shift
work=$(mktemp -d "${TMPDIR:-/tmp}/windbob_accuracy.XXXXXX")
if [[ "${WINDBOB_ACCURACY_KEEP:-0}" == 1 ]]; then
  echo "work folder: $work"
else
  trap 'rm -rf "$work"' EXIT
fi
now() { date +%s.%N; }
elapsed() { awk -v a="$1" -v b="$(now)" 'BEGIN { printf "%.1f", b - a }'; }

t=$(now)
if [[ -n "${WINDBOB_ACCURACY_CAMPAIGN:-}" ]]; then
  # A campaign generated before with the same arguments, to try a change quickly.
  cp -r "$WINDBOB_ACCURACY_CAMPAIGN" "$work/c"
  echo "campaign from $WINDBOB_ACCURACY_CAMPAIGN"
else
  "$bin/windbob-synth" --out "$work/c" "$@" >"$work/synth.log" 2>&1 || {
    cat "$work/synth.log"
    echo "windbob-synth failed"
    exit 1
  }
  echo "windbob-synth: $(elapsed "$t") s"
fi
# A pivot in the manifest would make the pivot target trivially met.
jq -e 'has("camera")' "$work/c/manifest.json" >/dev/null
jq 'del(.camera.pivot_px)' "$work/c/manifest.json" >"$work/c/manifest_fit.json"

t=$(now)
if ! "$bin/windbob" run "$work/c/manifest_fit.json" --store "$work/s.sqlite" --plain \
  --jobs "${WINDBOB_ACCURACY_JOBS:-2}" >"$work/run.out" 2>"$work/run.log"; then
  tail -40 "$work/run.log"
  echo "windbob run failed"
  exit 1
fi
echo "windbob run: $(elapsed "$t") s"
cat "$work/run.out"
"$bin/windbob_angle_accuracy" "$work/s.sqlite" "$work/c/truth.json" --wind --check
