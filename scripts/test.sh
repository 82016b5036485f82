#!/usr/bin/env bash
# Sets up, builds and runs the whole test suite:
#   1. the Release build, every CTest program (GUI and rendering tests under
#      a virtual X server);
#   2. the whole suite once more, built with AddressSanitizer +
#      UndefinedBehaviorSanitizer (GUI and rendering tests under xvfb too);
#   3. a short run of every libFuzzer target on its seed corpus.
# Stages 2 and 3 can be skipped with ROCKETSIM_QUICK=1 (for local runs).
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
build="$here/build"

"$here/scripts/setup.sh" "$build"
log="$(mktemp)"
trap 'rm -f "$log"' EXIT
# Number of tests a ctest run passed, from its closing line.
passed() { sed -n 's/.*tests passed, 0 tests failed out of \([0-9]*\).*/\1/p' "$log" | tail -n 1; }

echo "== Release test suite"
(cd "$build" && xvfb-run -a -s "-screen 0 1920x1080x24" ctest --output-on-failure -j2 "$@") | tee "$log"
n_release=$(passed)

echo "== Debian package (built, unpacked into a scratch root, run)"
"$here/scripts/package.sh" "$build"

if [ "${ROCKETSIM_QUICK:-0}" = "1" ]; then
  exit 0
fi

echo "== AddressSanitizer + UndefinedBehaviorSanitizer test suite"
asan="$here/build-asan"
cmake -S "$here" -B "$asan" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DROCKETSIM_SANITIZE=ON \
  -DROCKETSIM_BUILD_GUI=ON -DROCKETSIM_BUILD_VIZ=ON -DROCKETSIM_BUILD_BENCHMARKS=OFF >/dev/null
cmake --build "$asan" -j"$(nproc)"
supp=":suppressions=$here/tests/lsan.supp"
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
# The non-graphical tests with the full unwinder (Open MPI has no frame
# pointers; see tests/lsan.supp).
(cd "$asan" && LSAN_OPTIONS="print_suppressions=0:fast_unwind_on_malloc=0$supp" \
  ctest --output-on-failure -j2 -L 'simcore|designer|cli') | tee "$log"
n_asan=$(passed)
# The GUI and rendering tests with the fast unwinder (the full one makes
# Mesa's shader compiler crawl) and libraries kept loaded, so that leaks are
# attributable (tests/support/no_dlclose.cpp; ASan must then accept a
# preloaded library ahead of its runtime).
(cd "$asan" && xvfb-run -a -s "-screen 0 1920x1080x24" env \
  LD_PRELOAD="$asan/tests/librocketsim_no_dlclose.so" ASAN_OPTIONS="$ASAN_OPTIONS:verify_asan_link_order=0" \
  LSAN_OPTIONS="print_suppressions=0$supp" ctest --output-on-failure -j2 -L 'viz|app') | tee "$log"
n_asan=$((n_asan + $(passed)))
unset ASAN_OPTIONS UBSAN_OPTIONS

echo "== Fuzz targets (short run on the seed corpora)"
"$here/scripts/fuzz.sh" --runs 2000
n_fuzz=$(ls "$here"/tests/fuzz/fuzz_*.cpp | wc -l)
echo "Release: $n_release CTest programs, sanitizers: $n_asan, fuzz targets: $n_fuzz"
echo "ci: $((n_release + n_asan + n_fuzz)) passed, 0 failed"
