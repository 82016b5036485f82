#!/usr/bin/env bash
# Sets up, builds and runs the whole test suite:
#   1. the Release build, every CTest program (GUI and rendering tests under
#      a virtual X server);
#   2. the non-graphical suite (labels simcore, designer, cli) once more,
#      built with AddressSanitizer + UndefinedBehaviorSanitizer;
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

if [ "${ROCKETSIM_QUICK:-0}" = "1" ]; then
  exit 0
fi

echo "== AddressSanitizer + UndefinedBehaviorSanitizer test suite (simcore, designer, cli)"
asan="$here/build-asan"
cmake -S "$here" -B "$asan" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DROCKETSIM_SANITIZE=ON \
  -DROCKETSIM_BUILD_GUI=OFF -DROCKETSIM_BUILD_VIZ=OFF -DROCKETSIM_BUILD_BENCHMARKS=OFF >/dev/null
cmake --build "$asan" -j"$(nproc)"
supp=""
[ -f "$here/tests/lsan.supp" ] && supp=":suppressions=$here/tests/lsan.supp"
(cd "$asan" && ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 \
  UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 LSAN_OPTIONS="print_suppressions=0:fast_unwind_on_malloc=0$supp" \
  ctest --output-on-failure -j2 -L 'simcore|designer|cli') | tee "$log"
n_asan=$(passed)

echo "== Fuzz targets (short run on the seed corpora)"
"$here/scripts/fuzz.sh" --runs 2000
n_fuzz=$(ls "$here"/tests/fuzz/fuzz_*.cpp | wc -l)
echo "Release: $n_release CTest programs, sanitizers: $n_asan, fuzz targets: $n_fuzz"
echo "ci: $((n_release + n_asan + n_fuzz)) passed, 0 failed"
