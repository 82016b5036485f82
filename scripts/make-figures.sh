#!/usr/bin/env bash
# Re-makes the paper's figures in docs/figures/ from the bundled study
# (rocketsim-cli study, 500 runs per scenario, seed 1). Needs a built tree
# (scripts/setup.sh) and an X server (run under xvfb-run -a on a headless box).
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
cli="${ROCKETSIM_CLI:-$here/build/app/rocketsim-cli}"
out="$here/docs/figures"
S="$(mktemp -d)"
trap 'rm -rf "$S"' EXIT
"$cli" study "$S" --runs 500 --seed 1 --quiet > "$S/table5.txt"
mkdir -p "$out"
r() { "$cli" render "$@"; }
std=(--label "standard")
r "$S/standard.csv" --scale cube --size 1280x960 "${std[@]}" --title "Standard launch conditions: 50 of 500 trajectories and the 1-sigma region" --png "$out/fig04_standard.png"
r "$S/wind.csv" --scale cube --size 1280x960 --label "southerly wind" --title "Strong southerly wind: 50 of 500 trajectories and the 1-sigma region" --png "$out/fig06_wind.png"
r "$S/standard.csv" --compare "$S/wind.csv" --block 20 --no-tracks --scale cube --size 1280x960 "${std[@]}" --label-compare "southerly wind" --title "1-sigma region: standard vs. southerly wind (20 m blocks)" --png "$out/fig07_wind_comparison.png"
r "$S/standard.csv" --compare "$S/parachute_failure.csv" --block 20 --no-tracks --scale cube --size 1280x960 "${std[@]}" --label-compare "parachute failure" --title "1-sigma region: standard vs. parachute failure (20 m blocks)" --png "$out/fig09_parachute_comparison.png"
r "$S/standard.csv" --compare "$S/parachute_failure.csv" --block 20 --no-tracks --scale cube --size 1280x960 --view side "${std[@]}" --label-compare "parachute failure" --title "1-sigma region: standard vs. parachute failure, side view" --png "$out/fig10_parachute_comparison_side.png"
r "$S/standard.csv" --compare "$S/parachute_failure.csv" --volumes --no-tracks --scale cube --size 1280x960 "${std[@]}" --label-compare "parachute failure" --title "1-sigma regions: standard and parachute failure" --png "$out/fig09b_parachute_volumes.png"
r "$S/standard.csv" --compare "$S/parachute_failure.csv" --slice 750 --size 900x800 "${std[@]}" --label-compare "parachute failure" --title "1-sigma region at 750 m" --png "$out/fig11a_slice_750m.png"
r "$S/standard.csv" --compare "$S/parachute_failure.csv" --slice 300 --size 900x800 "${std[@]}" --label-compare "parachute failure" --title "1-sigma region at 300 m" --png "$out/fig11b_slice_300m.png"
r "$S/standard.csv" --compare "$S/thrust.csv" --block 20 --no-tracks --scale cube --size 1280x960 "${std[@]}" --label-compare "thrust sigma 5 %" --title "1-sigma region: standard vs. variable thrust (20 m blocks)" --png "$out/fig13_thrust_comparison.png"
r "$S/standard.csv" --compare "$S/thrust.csv" --slice 2100 --size 900x800 "${std[@]}" --label-compare "thrust sigma 5 %" --title "1-sigma region at 2100 m" --png "$out/fig14a_slice_2100m.png"
r "$S/standard.csv" --compare "$S/thrust.csv" --slice 500 --size 900x800 "${std[@]}" --label-compare "thrust sigma 5 %" --title "1-sigma region at 500 m" --png "$out/fig14b_slice_500m.png"
cat "$S/table5.txt"
