#!/usr/bin/env bash
# Checks the layer rule of docs/architecture.md ("Layers"): a folder includes
# only itself and folders listed before it below. Reads every quoted include of
# pipeline/, stages/, reports/ and datasets/ in those folders' sources and
# exits 1 listing each one that points up, or comes from or goes to a folder the
# list does not name (a new folder must take its place here first).
set -euo pipefail
cd "$(dirname "$0")/.."

# Bottom first. "stages/*" stands for every stage folder not named on its own.
layers=(
  pipeline/core
  datasets/reference  # the reference physics: includes nothing of windbob
  pipeline/model
  pipeline/config
  datasets            # windbob-synth: model, manifest, reference physics only
  pipeline/store
  pipeline/signal
  pipeline/anemometer
  pipeline/video
  pipeline/init      # windbob init: a starting manifest from a folder of videos and logs
  pipeline/calibrate # windbob-calibrate: the camera's intrinsics and lens from a board
  pipeline/vision
  pipeline/kinematics
  pipeline/estimate
  pipeline/fit
  pipeline/summary    # window summaries, their uncertainty, the diagnosed model's estimates
  pipeline/diagnose
  stages/common
  "stages/*"
  reports
  stages/report       # windbob-report, over reports/
  pipeline/campaign   # the driver runs every stage and the report
  stages/windbob
)

includes=$(grep -rnE '^[[:space:]]*#[[:space:]]*include[[:space:]]*"(pipeline|stages|reports|datasets)/' \
             --include='*.h' --include='*.cc' --include='*.hpp' --include='*.cpp' \
             pipeline stages reports datasets || true)

awk -v layers="${layers[*]}" '
  # The folder a path belongs to: pipeline/X, stages/X, datasets/reference,
  # datasets or reports.
  function folder(path,   n, a) {
    n = split(path, a, "/")
    if (a[1] == "reports") return "reports"
    if (a[1] == "datasets") return (n > 2 && a[2] == "reference") ? "datasets/reference" : "datasets"
    return a[1] "/" a[2]
  }
  function rank(f) {
    if (f in r) return r[f]
    if (f ~ /^stages\// && ("stages/*" in r)) return r["stages/*"]
    return 0
  }
  BEGIN { n = split(layers, l, " "); for (i = 1; i <= n; ++i) r[l[i]] = i }
  {
    # file:line:#include "target"
    file = $0; sub(/:.*/, "", file)
    rest = substr($0, length(file) + 2); line = rest; sub(/:.*/, "", line)
    target = rest; sub(/^[^"]*"/, "", target); sub(/".*/, "", target)
    from = folder(file); to = folder(target)
    if (!rank(from)) { unknown[from] = 1; next }
    if (!rank(to)) { unknown[to] = 1; next }
    if (rank(to) > rank(from)) {
      printf "%s:%s: %s includes %s, a layer above it\n", file, line, from, target
      ++bad
    }
  }
  END {
    for (f in unknown) { printf "%s: not in the layer list of scripts/check_layers.sh\n", f; ++bad }
    if (bad) {
      printf "check_layers: %d problem(s); the order is in docs/architecture.md, \"Layers\"\n", bad
      exit 1
    }
    print "check_layers: every include points down or sideways"
  }' <<<"$includes"
