#pragma once
// From the document's rocket to what the flight core and the live figures
// need: the vehicle tables (through the designer library) and the design's
// mass / CG / CP / stability at lift-off.
#include <QString>

#include "rocketmodel.h"
#include "simcore/flight/vehicle.h"

namespace app {

/// The vehicle tables to fly. Throws std::runtime_error with the reason
/// (no stages, no motor, unresolved motor...).
simcore::Vehicle buildVehicle(const RocketDesign& design);

/// Live figures of the design shown in the design tab and the status bar.
struct DesignFigures {
    bool valid = false;
    QString problem;          ///< why not valid
    double mass = 0.0;        ///< kg at lift-off (with motors)
    double cg = 0.0;          ///< m from the nose tip
    double cp = 0.0;          ///< m from the nose tip (subsonic, zero AoA)
    double length = 0.0;      ///< m
    double maxDiameter = 0.0; ///< m
    double margin = 0.0;      ///< calibres: (CP - CG) / max diameter
    double cna = 0.0;         ///< normal-force slope per rad
};
DesignFigures designFigures(const RocketDesign& design);

} // namespace app
