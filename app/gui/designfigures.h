#pragma once
// The live figures of the document's rocket shown in the design tab and
// the status bar: mass / CG / CP / stability at lift-off (through the
// designer library).
#include <QString>

#include "designer/model/components.h"

namespace app {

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
DesignFigures designFigures(const designer::Rocket& rocket);

} // namespace app
