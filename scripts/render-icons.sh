#!/usr/bin/env bash
# Renders the PNG sizes of the program's icon from its SVG
# (resources/desktop/icons/rocketsim.svg -> icons/<N>x<N>/rocketsim.png).
# Run after editing the SVG and commit the PNGs with it; needs rsvg-convert
# (Debian: librsvg2-bin). The build only installs them.
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
icons="$here/resources/desktop/icons"
for n in 16 22 24 32 48 64 128 256 512; do
  mkdir -p "$icons/${n}x${n}"
  rsvg-convert -w "$n" -h "$n" "$icons/rocketsim.svg" -o "$icons/${n}x${n}/rocketsim.png"
done
