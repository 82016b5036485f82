#!/usr/bin/env bash
# Builds the libFuzzer targets with clang (ASan + UBSan) and runs each on
# its seed corpus. Usage:
#   scripts/fuzz.sh [--runs N] [--seconds S] [target...]
# (both limits given: the run stops at the first; FUZZ_NO_BUILD=1 skips the
# configure and build, FUZZ_JOBS sets the build parallelism, default 2)
# Default: 2000 executions per target past the corpus (the CI smoke run).
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
build="$here/build-fuzz"
limit=()
targets=()
while [ $# -gt 0 ]; do
  case "$1" in
    --runs) limit+=(-runs="$2"); shift 2 ;;
    --seconds) limit+=(-max_total_time="$2"); shift 2 ;;
    *) targets+=("$1"); shift ;;
  esac
done
# both given: whichever comes first
[ ${#limit[@]} -gt 0 ] || limit=(-runs=2000)

need=()
for p in clang libclang-rt-14-dev; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || need+=("$p")
done
if [ ${#need[@]} -gt 0 ]; then
  SUDO=""; [ "$(id -u)" -eq 0 ] || SUDO=sudo
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${need[@]}"
fi

if [ ${#targets[@]} -eq 0 ]; then
  mapfile -t targets < <(cd "$here/tests/fuzz" && ls fuzz_*.cpp | sed 's/\.cpp$//')
fi
if [ -z "${FUZZ_NO_BUILD:-}" ]; then
CC=clang CXX=clang++ cmake -S "$here" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DROCKETSIM_FUZZ=ON -DROCKETSIM_BUILD_TESTS=OFF -DROCKETSIM_BUILD_GUI=OFF \
  -DROCKETSIM_BUILD_VIZ=OFF -DROCKETSIM_WITH_MPI=OFF -DROCKETSIM_BUILD_BENCHMARKS=OFF \
  -DCMAKE_CXX_FLAGS="-fno-sanitize-recover=undefined" >/dev/null
# (UBSan findings abort, so libFuzzer keeps them as crashes instead of
# printing a line and going on.)
cmake --build "$build" --target "${targets[@]}" make_shard_seeds -j"${FUZZ_JOBS:-2}"
# Shard files and their JSON headers have no real samples in tests/data:
# write a small valid one with the current format.
mkdir -p "$build/seeds/fuzz_shard" "$build/seeds/fuzz_json"
"$build/tests/fuzz/make_shard_seeds" "$build/seeds/fuzz_shard"
mv -f "$build/seeds/fuzz_shard/header.json" "$build/seeds/fuzz_json/header.json"
fi

# Seed corpora: the real files of each format from the test data, plus the
# regression inputs the fuzzers found (tests/fuzz/regressions/<target>/).
seed() {
  local t="$1"
  case "$t" in
    fuzz_simulation_input) find "$here/tests/data" -name 'SimulationInput*.xml' ;;
    fuzz_uncertainty) find "$here/tests/data" -name 'Uncertainty*.xml' ;;
    fuzz_wind_xml) find "$here/tests/data" -path '*Atmospheres*' -name '*.xml' ;;
    fuzz_wind_csv) find "$here/tests/data" "$here/resources" -name '*wind*.csv' ;;
    fuzz_motor_xml) find "$here/tests/data" -path '*Motors*' -name '*.xml' ;;
    fuzz_trajectory_csv) find "$here/tests/data" -name '*.csv' -size -64k ;;
    fuzz_output_xml) find "$here/tests/data" -name 'SimulationOutput*.xml' ;;
    fuzz_eng) find "$here/tests/data" "$here/resources/motors" -name '*.eng' -size -64k ;;
    fuzz_rse) find "$here/tests/data" "$here/resources/motors" -name '*.rse' ;;
    fuzz_design) find "$here/tests/data" "$here/resources" -name '*.rsim' ;;
    fuzz_ork) find "$here/tests/data" -name '*.ork' -size -256k ;;
    fuzz_rocksim) find "$here/tests/data" -name '*.rkt' ;;
    fuzz_rasaero) find "$here/tests/data" -name '*.CDX1' ;;
    fuzz_drag_csv) find "$here/tests/data" -iname '*drag*.csv' ;;
    fuzz_shard) find "$build/seeds/fuzz_shard" -type f ;;
    fuzz_json) find "$build/seeds/fuzz_json" -type f ;;
  esac
  # hand-written samples where tests/data has none (tests/fuzz/seeds/<target>/)
  [ -d "$here/tests/fuzz/seeds/$t" ] && find "$here/tests/fuzz/seeds/$t" -type f
  [ -d "$here/tests/fuzz/regressions/$t" ] && find "$here/tests/fuzz/regressions/$t" -type f
  return 0
}

status=0
for t in "${targets[@]}"; do
  corpus="$build/corpus/$t"
  mkdir -p "$corpus"
  seed "$t" | while read -r f; do [ -f "$f" ] && cp -f "$f" "$corpus/$(basename "$f")"; done
  if [ "$t" = fuzz_ork ]; then
    # The zipped files exercise the archive reader; their XML, stored plain,
    # lets the fuzzer reach the component parser without deflating first.
    for f in "$here"/tests/data/openrocket/*.ork; do
      python3 -c 'import sys, zipfile; z = zipfile.ZipFile(sys.argv[1]); sys.stdout.buffer.write(z.read(next(n for n in z.namelist() if n.endswith(".ork"))))' \
        "$f" > "$corpus/$(basename "$f" .ork).xml" 2>/dev/null || rm -f "$corpus/$(basename "$f" .ork).xml"
    done
  fi
  echo "== $t ($(ls "$corpus" | wc -l) seed files)"
  if ! (cd "$build" && "./tests/fuzz/$t" "${limit[@]}" -max_len=262144 -timeout=10 -rss_limit_mb=2048 \
        -artifact_prefix="$build/artifacts-$t-" "$corpus" 2>&1 | tail -n 3); then
    status=1
  fi
  echo "   corpus after the run: $(ls "$corpus" | wc -l) files"
done
exit $status
