#!/usr/bin/env bash
# Makes the bundled example weather file resources/examples/weather/
# spaceport_2024-06-21.grib2 with ecCodes' grib_filter (libeccodes-tools)
# from its regular_ll_pl_grib2 sample: a 3 x 3, 0.25 deg grid around
# Spaceport America (32.99 N, 106.97 W, 1401 m), nine pressure levels
# 900..200 hPa (900 hPa lies below the ground there, as in a real model),
# two forecast steps (2024-06-21 12:00Z and 18:00Z) and five ensemble members
# (perturbationNumber 0..4). The fields are made up, a plausible early-summer
# afternoon over southern New Mexico: westerlies increasing with height,
# members differing by up to +-3 m/s, the low levels warming by 3 K and the
# wind freshening by 2 m/s between the steps.
# Usage: scripts/make-example-weather.sh [OUT.grib2]
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
out="${1:-$here/resources/examples/weather/spaceport_2024-06-21.grib2}"
samples="$(codes_info -s)"
rules="$(mktemp)"
trap 'rm -f "$rules"' EXIT
rm -f "$out"
awk -v out="$out" 'BEGIN {
  split("900 850 700 600 500 400 300 250 200", lev, " ")
  split("1000 1540 3170 4420 5890 7600 9690 10950 12420", gh, " ")
  split("307 303 288 278 267 254 237 227 218", t, " ")
  split("2 3 6 9 12 16 22 25 24", u, " ")
  split("4 4 3 1 -1 -2 -3 -3 -2", v, " ")
  split("18 20 28 32 30 28 25 22 15", r, " ")
  nvar = split("gh t u v r", var, " ")
  for (step = 0; step <= 6; step += 6)
    for (m = 0; m <= 4; ++m)
      for (k = 1; k <= 9; ++k)
        for (n = 1; n <= nvar; ++n) {
          vals = ""
          # rows north to south (33.25, 33.0, 32.75), columns west to east
          for (j = 0; j < 3; ++j)
            for (i = 0; i < 3; ++i) {
              dy = 1 - j; dx = i - 1   # grid steps north / east of the centre
              h = step / 6
              if (var[n] == "gh") x = gh[k] + 4 * dy - 2 * dx + 6 * h * (k <= 3) + 3 * (m - 2)
              if (var[n] == "t")  x = t[k] - 0.4 * dy + 0.2 * dx + 3 * h * (k <= 3) + 0.3 * (m - 2)
              if (var[n] == "u")  x = u[k] + 0.5 * dy + 0.3 * dx + 2 * h + 1.5 * (m - 2)
              if (var[n] == "v")  x = v[k] - 0.3 * dy + 0.2 * dx + ((3 * m) % 5 - 2)
              if (var[n] == "r")  x = r[k] + 2 * dy - 4 * h * (k <= 3)
              vals = vals (vals == "" ? "" : ",") sprintf("%.2f", x)
            }
          print "set productDefinitionTemplateNumber = 1;"
          print "set typeOfEnsembleForecast = 3;"
          print "set numberOfForecastsInEnsemble = 5;"
          print "set perturbationNumber = " m ";"
          print "set shortName = \"" var[n] "\";"
          print "set typeOfLevel = \"isobaricInhPa\";"
          print "set level = " lev[k] ";"
          print "set dataDate = 20240621;"
          print "set dataTime = 1200;"
          print "set step = " step ";"
          print "set Ni = 3; set Nj = 3;"
          print "set latitudeOfFirstGridPointInDegrees = 33.25;"
          print "set latitudeOfLastGridPointInDegrees = 32.75;"
          print "set longitudeOfFirstGridPointInDegrees = 252.75;"
          print "set longitudeOfLastGridPointInDegrees = 253.25;"
          print "set iDirectionIncrementInDegrees = 0.25;"
          print "set jDirectionIncrementInDegrees = 0.25;"
          print "set jScansPositively = 0;"
          print "set bitsPerValue = 16;"
          print "set values = {" vals "};"
          print "write \"" out "\";"
        }
}' > "$rules"
grib_filter "$rules" "$samples/regular_ll_pl_grib2.tmpl"
echo "wrote $out ($(grib_count "$out") messages)" >&2
