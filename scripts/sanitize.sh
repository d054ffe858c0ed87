#!/usr/bin/env bash
# The CI test subset (ctest -LE slow) built with AddressSanitizer and
# UndefinedBehaviorSanitizer, in a build dir of its own (build-asan, or
# WINDBOB_ASAN_BUILD_DIR). Any memory error, leak or undefined behaviour fails
# the test it happens in (-fno-sanitize-recover: UB aborts instead of warning).
#
# Left out, and why:
#   web                     the simulator page is WebAssembly built by emcc,
#                           none of it is this native build;
#   windbob_accuracy_1080p  a 1080p campaign: ~130 s of CPU in a plain build,
#                           several times that under ASan; the same code paths
#                           run at small scale in the other tests.
# WINDBOB_SANITIZE_EXCLUDE (a ctest -E regex) replaces the second.
set -uo pipefail
cd "$(dirname "$0")/.."
build=${WINDBOB_ASAN_BUILD_DIR:-build-asan}
jobs=${WINDBOB_JOBS:-$(nproc)}
exclude=${WINDBOB_SANITIZE_EXCLUDE:-^windbob_accuracy_1080p$}

launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
# UBSan's null, alignment and object-size checks are left to ASan, which reports
# a null dereference as SEGV and any out-of-bounds access through its shadow
# memory. Together with ASan they made Ceres' Jet arithmetic 3.6 times slower
# again (an RK4 loop in Jets: 24 s against 6.8 s without them, 0.66 s plain),
# which put the campaign-sized tests at tens of minutes each.
flags="-fsanitize=address,undefined -fno-sanitize=null,alignment,object-size"
flags+=" -fno-sanitize-recover=undefined -fno-omit-frame-pointer"
t0=$(date +%s)
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo "${launcher[@]}" \
  -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" \
  -DCMAKE_SHARED_LINKER_FLAGS="-fsanitize=address,undefined" >/dev/null || exit 1
cmake --build "$build" -j "$jobs" || exit 1
t1=$(date +%s)

# halt_on_error: the first report ends the process, so the test fails with it.
# Full stacks on malloc, so that the leak suppressions (system libraries'
# once-per-process allocations, tests/sanitizers/lsan.supp) match.
export ASAN_OPTIONS=${ASAN_OPTIONS:-halt_on_error=1:detect_leaks=1:fast_unwind_on_malloc=0}
export LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$PWD/tests/sanitizers/lsan.supp}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
log=$(mktemp)
ctest --test-dir "$build" --output-on-failure -j "$jobs" -LE 'slow|web' -E "$exclude" "$@" |
  tee "$log"
rc=${PIPESTATUS[0]}
# The sanitizers make the code several times slower, so a test can exceed the
# time limit it has in a plain build. A timeout is not a sanitizer finding:
# such tests run again one at a time, and only their second result counts.
mapfile -t timed_out < <(sed -n 's/^.*Test *#[0-9]*: \([^ ]*\) .*\*\*\*Timeout.*$/\1/p' "$log")
if ((rc != 0 && ${#timed_out[@]})) &&
   ! grep -q '\*\*\*Failed\|(Failed)\|\*\*\*Exception\|Not Run' "$log"; then
  echo "sanitize: ${#timed_out[@]} test(s) timed out under load; again one at a time: ${timed_out[*]}"
  names=$(printf '%s|' "${timed_out[@]}")
  ctest --test-dir "$build" --output-on-failure -j 1 -R "^(${names%|})\$"
  rc=$?
fi
rm -f "$log"
t2=$(date +%s)
echo "sanitize: build $((t1 - t0)) s, tests $((t2 - t1)) s, ctest exit $rc"
exit $rc
