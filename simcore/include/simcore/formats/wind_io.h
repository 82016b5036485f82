#pragma once
// Wind profile files: the original system's WindProfile XML
// (samples: tests/data/crs/Atmospheres/*.xml) and a CSV form. Conventions (see
// docs/formats.md): altitudes in m above the launch site; the east / north /
// up components are the original's XWind / YWind / ZWind, i.e. the vector
// the wind blows FROM (simcore::WindProfile's convention).
//
// CSV: '#' starts a comment line; the header names the columns, either
//   altitude_m,east_mps,north_mps[,up_mps][,density_kgm3][,temperature_k]
// or
//   altitude_m,speed_mps,direction_deg[,up_mps][,density_kgm3][,temperature_k]
// where direction_deg is where the wind comes from, degrees clockwise from
// north (meteorological): east = speed sin(dir), north = speed cos(dir).
#include <string>

#include "simcore/core/input_error.h"
#include "simcore/flight/vehicle.h"

namespace simcore {

/// Original WindProfile XML (Name, Altitude, XWind, YWind, ZWind, optional
/// Rho, Theta). Throws InputError.
WindProfile readWindProfileXml(const std::string& path);
WindProfile parseWindProfileXml(const std::string& xmlText, const std::string& fileName);

/// CSV wind profile (columns above). Throws InputError naming line and column.
WindProfile readWindCsv(const std::string& path);
WindProfile parseWindCsv(const std::string& text, const std::string& fileName);

/// Either form: XML if the file starts with '<' (after whitespace / BOM),
/// CSV otherwise.
WindProfile readWindProfile(const std::string& path);

/// Write the CSV form (east/north/up columns, plus density/temperature if
/// present), atomically, numbers exact.
void writeWindCsv(const std::string& path, const WindProfile& w);
std::string formatWindCsv(const WindProfile& w);

/// Check a profile: equal lengths, strictly increasing altitudes, finite
/// values, positive density/temperature. Returns problems (empty = valid).
std::vector<std::string> validateWindProfile(const WindProfile& w);

/// Replace the case's wind by `w`. If `w` carries density and temperature
/// and `withAtmosphere` is set, the atmosphere becomes that table too.
void applyWindProfile(SimulationCase& sc, const WindProfile& w, bool withAtmosphere = false);

} // namespace simcore
