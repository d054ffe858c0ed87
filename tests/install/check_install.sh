#!/bin/sh
# check_install.sh CMAKE BUILD_DIR PREFIX: installs BUILD_DIR into PREFIX and checks
# that the installed windbob runs each stage its --help lists from PREFIX/bin,
# with nothing of the build tree on PATH, and that the schema and docs are there.
set -eu
cmake=$1 build=$2 prefix=$3
rm -rf "$prefix"
"$cmake" --install "$build" --prefix "$prefix" >/dev/null
cd /
export PATH=/usr/local/bin:/usr/bin:/bin
help=$("$prefix/bin/windbob" --help)
stages=$(echo "$help" | awk '/^Stages/ { on = 1; next } on && /^  [a-z]/ { print $1 } on && /^$/ { on = 0 }')
[ -n "$stages" ] || { echo "windbob --help lists no stages"; exit 1; }
for s in $stages; do
  [ -x "$prefix/bin/windbob-$s" ] || { echo "not installed: bin/windbob-$s"; exit 1; }
  out=$("$prefix/bin/windbob" "$s" --help 2>&1) || { echo "windbob $s --help: $out"; exit 1; }
  echo "$out" | grep -q "^Usage: windbob-$s" || { echo "windbob $s did not run windbob-$s: $out"; exit 1; }
done
for f in share/windbob/schema/001_core.sql share/windbob/schema/manifest.schema.json \
         share/doc/windbob/README.md share/doc/windbob/docs/architecture.md; do
  [ -f "$prefix/$f" ] || { echo "not installed: $f"; exit 1; }
done
echo "installed into $prefix: windbob and the stages" $stages
