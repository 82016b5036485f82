#!/usr/bin/env bash
# Main job: set up and build, fly the bundled example (the original
# system's sample rocket) and print its JSON summary, then open the desktop
# program on the bundled example project. Without a display (or with
# --no-gui) it stops after the summary.
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
build="$here/build"
"$here/scripts/setup.sh" "$build" >&2
"$build/app/rocketsim-cli" run "$here/resources/examples/SimulationInput.xml" --runs 1 --summary /dev/stdout
if [ "${1:-}" != "--no-gui" ] && [ -n "${DISPLAY:-}${WAYLAND_DISPLAY:-}" ]; then
  exec "$build/app/gui/rocketsim" "$here/resources/examples/example.rsim"
else
  echo "(no display: not opening the desktop program; run $build/app/gui/rocketsim $here/resources/examples/example.rsim)" >&2
fi
