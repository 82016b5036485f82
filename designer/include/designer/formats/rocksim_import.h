#pragma once
// Import of RockSim design files (.rkt, the XML of RockSim 8 and later,
// <RockSimDocument> with FileVersion 3 or 4). RockSim stores lengths in mm,
// masses in g, bulk densities in kg/m^3, surface densities in g/cm^2 and
// line densities in kg/m (= g/mm); angles in radians. Stage3Parts is the
// top stage (the sustainer), Stage1Parts the bottom booster.
//
// Carried over: nose cones, body tubes, transitions, trapezoidal, elliptical
// and custom fin sets, tube fins, launch lugs, inner tubes (motor mounts,
// clusters not), centering rings, bulkheads, engine blocks, couplers, mass
// objects, shock cords, parachutes, streamers, sub-assemblies (flattened
// into their parent), mass/CG overrides (UseKnownCG), finishes, stages and
// the motors and launch conditions of the stored simulations. Pods (external
// and detachable), ring tails and nose cones or transitions attached inside
// a body are not representable: their mass is kept as a mass component at
// their place, their aerodynamics is lost (a warning says so).
#include <string>

#include "designer/formats/foreign_design.h"

namespace designer {

class MotorDatabase;

/// Import a .rkt file; motors are looked up in `motors` (nullptr =
/// MotorDatabase::standard()). Throws ForeignFileError for files that cannot
/// be read (malformed XML, not a RockSim document, non-numeric or negative
/// dimensions).
ForeignImport importRockSim(const std::string& path, const MotorDatabase* motors = nullptr);
/// Same from the bytes of a file (`name` is used in messages).
ForeignImport importRockSimData(
    const std::string& data, const std::string& name, const MotorDatabase* motors = nullptr);

} // namespace designer
