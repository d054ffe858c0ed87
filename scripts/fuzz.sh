#!/usr/bin/env bash
# Fuzzes windbob's input parsers with libFuzzer: scripts/fuzz.sh SECONDS [HARNESS...]
# (default every harness: manifest campaign_spec anemometer_log image_sequence
# video), each in turn for SECONDS. Builds the harnesses of tests/fuzz with
# clang, ASan and UBSan in build-fuzz (or WINDBOB_FUZZ_BUILD_DIR), starting from
# the seeds in tests/fuzz/corpus; what the fuzzer learns is kept in
# build-fuzz/corpus/HARNESS for the next run. An input that crashes, leaks,
# hits undefined behaviour, runs out of memory or hangs is written to
# build-fuzz/findings/HARNESS/ (the log beside it in build-fuzz/logs/) and
# the script exits 1 after the last harness. Run it niced on a shared machine:
# nice -n 15 scripts/fuzz.sh 600.
set -uo pipefail
cd "$(dirname "$0")/.."
if [[ $# -lt 1 || ! $1 =~ ^[0-9]+$ ]]; then
  echo "usage: scripts/fuzz.sh SECONDS [HARNESS...]" >&2
  exit 2
fi
seconds=$1
shift
harnesses=("$@")
((${#harnesses[@]})) || harnesses=(manifest campaign_spec anemometer_log image_sequence video)
build=${WINDBOB_FUZZ_BUILD_DIR:-build-fuzz}
jobs=${WINDBOB_JOBS:-$(nproc)}

launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ \
  -DWINDBOB_FUZZ=ON "${launcher[@]}" >/dev/null || exit 1
cmake --build "$build" -j "$jobs" --target "${harnesses[@]/%/_fuzzer}" || exit 1

failed=()
for h in "${harnesses[@]}"; do
  corpus="$build/corpus/$h" findings="$build/findings/$h" log="$build/logs/$h.log"
  mkdir -p "$corpus" "$findings" "$(dirname "$log")"
  args=(-max_total_time="$seconds" -rss_limit_mb=2048 -timeout=30 -print_final_stats=1
        -artifact_prefix="$findings/")
  # Text inputs stay short; a video needs room for a few frames.
  if [[ $h == video ]]; then args+=(-max_len=65536); else args+=(-max_len=4096); fi
  [[ -f tests/fuzz/dict/$h.dict ]] && args+=(-dict="tests/fuzz/dict/$h.dict")
  echo "== $h: ${seconds} s"
  touch "$log.start"  # findings of earlier runs stay, but count only once
  # New inputs go to the first folder; the seeds and the kept findings in the
  # tree are only read (a finding that comes back fails at once).
  seeds=("tests/fuzz/corpus/$h")
  if [[ $h == video ]]; then  # made by ffmpeg, not kept in the tree
    bash tests/fuzz/make_video_seeds.sh "$build/seeds/video"
    seeds=("$build/seeds/video")
  fi
  [[ -d tests/fuzz/regressions/$h ]] && seeds+=("tests/fuzz/regressions/$h")
  "$build/bin/${h}_fuzzer" "${args[@]}" "$corpus" "${seeds[@]}" >"$log" 2>&1
  rc=$?
  new_findings=$(find "$findings" -type f -newer "$log.start" -printf '%f ')
  grep -E '^stat::(number_of_executed_units|average_exec_per_sec|peak_rss_mb)' "$log" | tr '\n' ' '
  echo "corpus: $(find "$corpus" -type f | wc -l) inputs"
  if ((rc != 0)) || [[ -n $new_findings ]]; then
    echo "!! $h: a finding (exit $rc): ${new_findings}in $findings, see $log"
    grep -m1 -E 'ERROR: |runtime error:|SUMMARY: ' "$log"
    failed+=("$h")
  fi
done

if ((${#failed[@]})); then
  echo "fuzz: findings in ${failed[*]}"
  exit 1
fi
echo "fuzz: no finding in ${harnesses[*]}"
