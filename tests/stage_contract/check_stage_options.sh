#!/usr/bin/env bash
# The options and exit statuses every stage executable shares
# (docs/architecture.md, "Stage executables"): each takes --store, --run,
# --force and -v; a bad option and a missing store exit 2, naming the problem;
# --run repeats, and a run the store lacks is an error naming it.
# Usage: check_stage_options.sh BIN_DIR STORE (STORE: a campaign store with
# wind runs t20, t40 and t60 and their estimates).
set -uo pipefail
bin=$1 store=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail=0
bad() { echo "FAIL: $*"; fail=1; }

for s in decode track kinematics fit estimate summarize diagnose report; do
  exe="$bin/windbob-$s"
  help=$("$exe" --help) || bad "windbob-$s --help exits $?"
  for o in --store --run --force -v, "Exit status:"; do
    grep -q -- "$o" <<<"$help" || bad "windbob-$s --help lacks $o"
  done
  "$exe" --store "$store" --no-such-option >/dev/null 2>"$work/err"
  rc=$?
  [ $rc -eq 2 ] || bad "windbob-$s with an unknown option exits $rc, not 2"
  grep -q -- "--no-such-option" "$work/err" || bad "windbob-$s does not name the unknown option"
  "$exe" --store "$work/none.sqlite" >/dev/null 2>"$work/err"
  rc=$?
  [ $rc -eq 2 ] || bad "windbob-$s on a missing store exits $rc, not 2"
  grep -q "^windbob-$s: error: $work/none.sqlite: no such store" "$work/err" ||
    bad "windbob-$s on a missing store says: $(cat "$work/err")"
  [ ! -e "$work/none.sqlite" ] || bad "windbob-$s created the missing store"
done

# --run repeats: the table has the two runs asked for, and no summary of the third.
out=$("$bin/windbob-summarize" --store "$store" --run t20 --run t60 --force 2>"$work/err")
rc=$?
[ $rc -eq 0 ] || bad "windbob-summarize --run t20 --run t60 exits $rc: $(cat "$work/err")"
grep -Eq '^t20 .* ± ' <<<"$out" || bad "no summary of t20: $out"
grep -Eq '^t60 .* ± ' <<<"$out" || bad "no summary of t60: $out"
grep -Eq '^t40 .*no summary' <<<"$out" || bad "t40 was summarised though not asked for: $out"
grep -q "debug" "$work/err" && bad "debug lines without -v"

"$bin/windbob-summarize" --store "$store" --run t99 >/dev/null 2>"$work/err"
rc=$?
[ $rc -eq 1 ] || bad "a run the store lacks exits $rc, not 1"
grep -q "no run 't99'" "$work/err" || bad "a run the store lacks is not named: $(cat "$work/err")"

# Leave the store summarised over every run, as the other tests of the fixture expect.
"$bin/windbob-summarize" --store "$store" --force >/dev/null 2>&1 || bad "summarize again failed"
[ $fail -eq 0 ] && echo "every stage executable takes the common options and exits as documented"
exit $fail
