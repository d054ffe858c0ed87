#!/usr/bin/env bash
# Installs the Debian packages windbob needs. Idempotent: quiet and fast when all
# are present, so scripts/test.sh and scripts/demo.sh can always call it.
set -euo pipefail

packages=(
  build-essential cmake pkg-config
  ccache                   # scripts/test.sh compiles through it when present
  libopencv-dev            # image processing, OpenCV video I/O fallback
  libavcodec-dev libavformat-dev libavutil-dev libswscale-dev  # fast YUV decode
  ffmpeg                   # encoding synthetic videos, decode benchmark
  libceres-dev libeigen3-dev
  libboost-dev             # Boost.Odeint and Boost.Math (headers) for the reference simulator
  libsqlite3-dev sqlite3
  nlohmann-json3-dev libcli11-dev libspdlog-dev libfmt-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  gnuplot-nox
  jq                       # scripts/bench.sh edits a generated manifest
  clang-format clang-tidy  # scripts/lint.sh
)
# The report test opens index.html in a real browser.
if [[ "${WINDBOB_NO_BROWSER:-0}" != 1 ]]; then
  packages+=(chromium)
fi
# The student simulator (scripts/web.sh) compiles the model to WebAssembly;
# emcc's JS optimiser needs acorn.
if [[ "${WINDBOB_NO_WEB:-0}" != 1 ]]; then
  packages+=(emscripten node-acorn)
fi

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
[[ ${#missing[@]} -eq 0 ]] && exit 0

echo "windbob setup: installing ${missing[*]}" >&2
sudo=""
[[ $(id -u) -ne 0 ]] && sudo="sudo"
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
$sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
echo "windbob setup: done" >&2
