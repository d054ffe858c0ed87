#!/usr/bin/env bash
# Peak memory of each stage: runs every stage executable on its own (--force)
# over one run of an existing store (the campaign-wide stages over the whole
# campaign) under /usr/bin/time and prints its maximum resident set size.
#   scripts/stage_memory.sh BUILD STORE RUN
set -euo pipefail
build=$1 store=$2 run=$3
bin="$build/bin"
peak() {  # peak NAME COMMAND...: prints "NAME: N MB" (maximum resident set size)
  local name=$1 out
  shift
  out=$(mktemp)
  if ! /usr/bin/time -f "%M" -o "$out" "$@" >/dev/null 2>"$out.log"; then
    echo "$name: failed"; tail -5 "$out.log"; rm -f "$out" "$out.log"; return 1
  fi
  awk -v n="$name" '{ printf "%-24s %7.1f MB\n", n ":", $1 / 1024 }' "$out"
  rm -f "$out" "$out.log"
}
peak "decode $run" "$bin/windbob-decode" --store "$store" --run "$run" --force
peak "track $run" "$bin/windbob-track" --store "$store" --run "$run" --force
peak "kinematics (campaign)" "$bin/windbob-kinematics" --store "$store" --force
peak "fit (campaign)" "$bin/windbob-fit" --store "$store" --force
peak "estimate $run" "$bin/windbob-estimate" --store "$store" --run "$run" --force
peak "summarize (campaign)" "$bin/windbob-summarize" --store "$store" --force
peak "report (campaign)" "$bin/windbob-report" --store "$store" --out "$(dirname "$store")/memory_report"
