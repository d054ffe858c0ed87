#!/usr/bin/env bash
# Builds windbob, installs it into a temporary prefix, checks that the installed
# programs run from there alone (every stage through `windbob STAGE --help`, and
# a small synthetic campaign decoded into a new store), then builds the .deb
# with cpack and checks its contents. Prints the .deb's path last.
#
#   scripts/package.sh        # WINDBOB_BUILD_DIR (default build), WINDBOB_JOBS,
#                             # WINDBOB_CMAKE_ARGS (extra configure arguments)
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
build=${WINDBOB_BUILD_DIR:-build}
jobs=${WINDBOB_JOBS:-$(nproc)}
fail() { echo "package.sh: $*" >&2; exit 1; }

# shellcheck disable=SC2086  # WINDBOB_CMAKE_ARGS is a list of arguments
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release ${WINDBOB_CMAKE_ARGS:-} >/dev/null
# Everything: cpack builds the whole project first anyway (its preinstall step).
cmake --build "$build" -j "$jobs"

work=$(mktemp -d "${TMPDIR:-/tmp}/windbob-package.XXXXXX")
trap 'rm -rf "$work"' EXIT
prefix=$work/prefix
# Every stage windbob lists runs from the prefix alone; the schema and docs are there.
sh tests/install/check_install.sh cmake "$build" "$prefix" >&2 || fail "the installed prefix is incomplete"
run() { (cd "$work" && env PATH=/usr/local/bin:/usr/bin:/bin "$@"); }
run "$prefix/bin/windbob-synth" --help >/dev/null || fail "$prefix/bin/windbob-synth --help failed"
stages=$(run "$prefix/bin/windbob" --help |
         awk '/^Stages/ { on = 1; next } on && /^  [a-z]/ { print $1 } on && /^$/ { on = 0 }')
# The installed programs create a store (schema embedded) and decode real videos.
run "$prefix/bin/windbob-synth" --out "$work/c" --scale 0.25 --duration-s 2 --seed 1 \
  >"$work/run.log" 2>&1 || { cat "$work/run.log" >&2; fail "windbob-synth could not make a campaign"; }
run "$prefix/bin/windbob" run "$work/c/manifest.json" --store "$work/c.sqlite" --until decode \
  --plain >"$work/run.log" 2>&1 || { cat "$work/run.log" >&2; fail "windbob run --until decode failed"; }
echo "package.sh: the installed programs run from $prefix" >&2

(cd "$build" && cpack -G DEB >"$work/cpack.log" 2>&1) || { cat "$work/cpack.log" >&2; fail "cpack failed"; }
deb=$(sed -n 's/^CPack: - package: \(.*\.deb\) generated\.$/\1/p' "$work/cpack.log")
[[ -f $deb ]] || { cat "$work/cpack.log" >&2; fail "cpack made no .deb"; }
contents=$(dpkg-deb -c "$deb")
for p in windbob windbob-synth $(sed 's/^/windbob-/' <<<"$stages"); do
  grep -q " ./usr/bin/$p\$" <<<"$contents" || fail "$deb lacks /usr/bin/$p"
done
grep -q ' ./usr/share/windbob/schema/001_core.sql$' <<<"$contents" || fail "$deb lacks the schema"
echo "package.sh: $(dpkg-deb -f "$deb" Package) $(dpkg-deb -f "$deb" Version), depends on: $(dpkg-deb -f "$deb" Depends)" >&2
echo "$deb"
