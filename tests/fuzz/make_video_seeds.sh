#!/usr/bin/env bash
# Writes the video harness's seed corpus into DIR: tiny clips made by ffmpeg's
# test pattern (5 frames, a few kB each), so no video is kept in the tree. An
# H.264 MP4 and a VP9 WebM.
set -euo pipefail
[[ $# -eq 1 ]] || { echo "usage: $0 DIR" >&2; exit 2; }
out=$1
mkdir -p "$out"
src=(-loglevel error -y -f lavfi -i testsrc=size=32x32:rate=5 -frames:v 5 -pix_fmt yuv420p)
ffmpeg "${src[@]}" -c:v libx264 "$out/testsrc_32x32_h264.mp4"
ffmpeg "${src[@]}" -c:v libvpx-vp9 "$out/testsrc_32x32_vp9.webm"
