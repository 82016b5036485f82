#pragma once
// The vehicle part of the document: a component design (designer::Rocket)
// or, for files imported from the original system, its ready-made vehicle
// tables.
#include "designer/model/components.h"
#include <QString>

#include "simcore/flight/vehicle.h"

namespace app {

struct RocketDesign {
    designer::Rocket rocket = designer::makeEmptyRocket();
    /// Tables imported from an original SimulationInput.xml. When set, they
    /// are flown instead of the (then usually empty) component design.
    bool useImportedTables = false;
    simcore::Vehicle importedVehicle;
    QString importedFrom; ///< file the tables came from
};

} // namespace app
