#!/usr/bin/env bash
# Sets up, builds and runs the whole test suite (GUI and rendering tests run
# under a virtual X server).
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
build="$here/build"
"$here/scripts/setup.sh" "$build"
cd "$build"
xvfb-run -a -s "-screen 0 1920x1080x24" ctest --output-on-failure -j2 "$@"
