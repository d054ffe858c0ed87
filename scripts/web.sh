#!/usr/bin/env bash
# Builds the student simulator: BUILD_DIR/web/index.html (default build/), one
# static file with the page, its script and the model compiled to WebAssembly
# (base64 inside), so it opens from file:// with no server and no network.
# The C++ is the pipeline's own (pipeline/model, the estimators, the signal
# filters) plus the bindings in web/bindings; needs emcc (scripts/setup.sh
# installs Debian's emscripten).
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
out="$build/web"
if ! command -v emcc >/dev/null 2>&1; then
  echo "web.sh: emcc not found (scripts/setup.sh installs emscripten and node-acorn)" >&2
  exit 1
fi
mkdir -p "$out/include" "$out/obj"
# emcc's JS optimiser needs acorn; Debian's node-acorn puts it where a node not
# from Debian does not look.
[[ -d /usr/share/nodejs/acorn ]] && export NODE_PATH=/usr/share/nodejs${NODE_PATH:+:$NODE_PATH}

# Only the header libraries the sources need, not all of /usr/include (its C
# library headers would shadow emscripten's).
for lib in eigen3/Eigen:Eigen nlohmann:nlohmann boost:boost ceres:ceres fmt:fmt; do
  src=/usr/include/${lib%%:*}
  [[ -d $src ]] || { echo "web.sh: $src missing (scripts/setup.sh installs it)" >&2; exit 1; }
  ln -sfn "$src" "$out/include/${lib##*:}"
done

sources=(
  pipeline/core/json_reader.cc
  pipeline/model/simulator.cc pipeline/model/derived.cc pipeline/model/scenario.cc
  pipeline/model/params_json.cc
  pipeline/signal/butterworth.cc pipeline/signal/iir_filter.cc pipeline/signal/derivatives.cc
  pipeline/signal/noise_floor.cc pipeline/estimate/settled_window.cc
  pipeline/estimate/angle_history.cc pipeline/estimate/still_noise.cc
  pipeline/estimate/planar_partials.cc pipeline/estimate/equilibrium_estimator.cc
  pipeline/estimate/ekf.cc pipeline/estimate/window_summary.cc
  web/bindings/spherical_rk4.cc web/bindings/window_dynamic.cc
  web/bindings/free_swing_cd_fit.cc web/bindings/web_api.cc
)
# fmt header-only: the page links no native library.
flags=(-std=c++20 -O2 -fexceptions -DEIGEN_DONT_PARALLELIZE -DFMT_HEADER_ONLY -I. -I"$out/include"
       -include web/bindings/libcxx_special_math.h)
# ccache serves emcc's compiles too (its clang), as it does the native build's.
command -v ccache >/dev/null && export EM_COMPILER_WRAPPER=ccache
objects=()
# An object is stale when it, or the dependency list emcc wrote beside it
# (-MMD), is missing, or when its source or any header it read is newer.
stale() {
  local o=$1 d=${1%.o}.d f
  [[ -f $o && -f $d ]] || return 0
  for f in $(sed -e 's/^[^:]*://' -e 's/\\$//' "$d"); do
    [[ $f -nt $o ]] && return 0
  done
  return 1
}
for s in "${sources[@]}"; do
  o="$out/obj/$(echo "${s%.cc}" | tr / _).o"
  objects+=("$o")
  if stale "$o"; then
    echo "web.sh: emcc $s" >&2
    nice -n 10 emcc "${flags[@]}" -MMD -MF "${o%.o}.d" -c "$s" -o "$o"
  fi
done
# Compiled synchronously (180 kB of wasm; Chromium allows it), so the model is
# ready before the load event: headless Chromium's --dump-dom then sees what
# the test hooks wrote without --virtual-time-budget, which would freeze
# performance.now() for the frame-time benchmark.
nice -n 10 emcc -O2 -fexceptions --bind "${objects[@]}" -o "$out/windbob_model.js" \
  -sSINGLE_FILE=1 -sMODULARIZE=1 -sEXPORT_NAME=createWindbobModel -sALLOW_MEMORY_GROWTH=1 \
  -sENVIRONMENT=web -sWASM_ASYNC_COMPILATION=0

# The page: the template with its style, the module and its scripts inlined.
page=web/page
awk -v page="$page" -v mod="$out/windbob_model.js" '
  function cat(f,   line) {
    while ((getline line < f) > 0) print line
    if (close(f) != 0) { print "web.sh: cannot read " f > "/dev/stderr"; exit 1 }
  }
  /<!-- INLINE css / { print "<style>"; cat(page "/" $4); print "</style>"; next }
  /<!-- INLINE model -->/ { print "<script>"; cat(mod); print "</script>"; next }
  /<!-- INLINE js / { print "<script>"; cat(page "/" $4); print "</script>"; next }
  { print }' "$page/index.html" >"$out/index.html.tmp"
mv "$out/index.html.tmp" "$out/index.html"
echo "web.sh: wrote $out/index.html ($(du -k "$out/index.html" | cut -f1) kB)" >&2
