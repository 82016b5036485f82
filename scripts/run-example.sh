#!/usr/bin/env bash
# Main job: set up, build, and fly the bundled example (the original
# system's sample rocket), printing the JSON summary.
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
build="$here/build"
"$here/scripts/setup.sh" "$build" >&2
"$build/app/rocketsim-cli" run "$here/resources/examples/SimulationInput.xml" --runs 1 --summary /dev/stdout
