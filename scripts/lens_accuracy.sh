#!/usr/bin/env bash
# θ through a distorting lens at 1080p, as a user would work: windbob-synth
# films a campaign and a chessboard through the same lens (k1 = -0.3, k2 = 0.1,
# p1 = p2 = 1e-3 unless LENS=K1,K2,P1,P2), windbob-calibrate calibrates the
# camera from the board, and `windbob run --until kinematics` runs twice on the
# same videos: with camera.calibration_file (centres undistorted) and with only
# the calibration's focal length and principal point (the lens ignored).
# windbob_angle_accuracy prints θ's RMS error against the truth for both; the
# target is 0.02° on the wind runs. Not part of CI (several CPU-minutes).
#
#   scripts/lens_accuracy.sh [BUILD_BIN_DIR]     (default build/bin)
#
# WINDBOB_LENS_KEEP=1 keeps the work folder (its path is printed).
set -euo pipefail
cd "$(dirname "$0")/.."
bin=${1:-build/bin}
lens=${LENS:--0.3,0.1,0.001,0.001}
work=$(mktemp -d "${TMPDIR:-/tmp}/windbob_lens.XXXXXX")
if [[ "${WINDBOB_LENS_KEEP:-0}" == 1 ]]; then echo "work folder: $work"; else trap 'rm -rf "$work"' EXIT; fi

cat >"$work/spec.json" <<JSON
{ "name": "lens-1080p", "seed": 3,
  "runs": [
    {"id": "free", "kind": "free_swing", "theta0_deg": 84, "duration_s": 30},
    {"id": "t50", "kind": "wind", "throttle_pct": 50, "wind_m_s": 4.35, "duration_s": 20},
    {"id": "t70", "kind": "wind", "throttle_pct": 70, "wind_m_s": 6.70, "duration_s": 20} ] }
JSON
"$bin/windbob-synth" "$work/spec.json" --out "$work/c" --distortion "$lens" >"$work/synth.log" 2>&1
"$bin/windbob-synth" "$work/spec.json" --out "$work/board" --distortion "$lens" --calibration-board \
  --board-supersample 2 >>"$work/synth.log" 2>&1
"$bin/windbob-calibrate" "$work/board/board.mp4" --out "$work/c/camera.yml" | tee "$work/calibrate.out"

f=$(awk '/^focal length/ { gsub(",", ""); printf "%.6f", sqrt($4 * $6) }' "$work/calibrate.out")
c=$(awk -F'[(,)]' '/principal point/ { print "[" $3 ", " $4 "]" }' "$work/calibrate.out")
jq 'del(.camera.focal_px, .camera.principal_px, .camera.distortion) | .camera.calibration_file = "camera.yml"' \
  "$work/c/manifest.json" >"$work/c/handled.json"
jq --argjson f "$f" --argjson c "$c" 'del(.camera.distortion) | .camera.focal_px = $f | .camera.principal_px = $c' \
  "$work/c/manifest.json" >"$work/c/ignored.json"
for m in handled ignored; do
  "$bin/windbob" run "$work/c/$m.json" --store "$work/$m.sqlite" --plain --until kinematics --jobs 2 \
    >"$work/$m.out" 2>"$work/$m.log" || { tail -20 "$work/$m.log"; exit 1; }
  echo "== lens $m (camera.$([[ $m == handled ]] && echo calibration_file || echo "focal_px + principal_px"))"
  "$bin/windbob_angle_accuracy" "$work/$m.sqlite" "$work/c/truth.json"
done
