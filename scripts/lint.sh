#!/usr/bin/env bash
# Checks the C++ formatting (.clang-format) of every source in pipeline/ stages/
# reports/ datasets/ tests/ web/ and exits 1 naming each file clang-format would
# change. With --tidy, also runs clang-tidy (.clang-tidy) over the build's
# compile_commands.json (WINDBOB_BUILD_DIR, default build), or over FILE... only.
#
#   scripts/lint.sh                    # format check
#   scripts/lint.sh --tidy [FILE...]   # format check, then clang-tidy
set -euo pipefail
cd "$(dirname "$0")/.."
tidy=0
files=()
for a in "$@"; do
  case $a in
    --tidy) tidy=1 ;;
    -h | --help) sed -n '2,9s/^# \{0,1\}//p' "$0"; exit 0 ;;
    -*) echo "lint.sh: unknown option $a (see --help)" >&2; exit 2 ;;
    *) files+=("$a") ;;
  esac
done
for tool in clang-format clang-tidy; do
  command -v "$tool" >/dev/null || bash scripts/setup.sh
done

roots=(pipeline stages reports datasets tests web)
mapfile -t sources < <(git ls-files -- "${roots[@]/%//*.cc}" "${roots[@]/%//*.h}")
unformatted=()
for f in "${sources[@]}"; do
  clang-format --dry-run --Werror "$f" >/dev/null 2>&1 || unformatted+=("$f")
done
status=0
if ((${#unformatted[@]})); then
  printf '%s\n' "${unformatted[@]}"
  echo "lint.sh: ${#unformatted[@]} of ${#sources[@]} files are not formatted" \
       "(clang-format -i FILE formats one)" >&2
  status=1
else
  echo "lint.sh: all ${#sources[@]} files formatted" >&2
fi

if ((tidy)); then
  build=${WINDBOB_BUILD_DIR:-build}
  [[ -f $build/compile_commands.json ]] ||
    { echo "lint.sh: no $build/compile_commands.json: configure the build first" >&2; exit 2; }
  if ((${#files[@]} == 0)); then
    # The project's own translation units (not the generated schema source).
    mapfile -t files < <(sed -n 's/^ *"file": "\(.*\)",\{0,1\}$/\1/p' "$build/compile_commands.json" |
                         grep -E "^$PWD/($(IFS='|'; echo "${roots[*]}"))/" | sort -u)
  fi
  # Findings fail the lint here; editors show them as warnings.
  if ! clang-tidy --quiet --warnings-as-errors='*' -p "$build" "${files[@]}"; then
    echo "lint.sh: clang-tidy found problems" >&2
    status=1
  fi
fi
exit $status
