#pragma once
// A flight problem from an OpenRocket file: the design with the motors of a
// stored simulation's configuration, turned into vehicle tables, with that
// simulation's launch site, wind and atmosphere. This is what
// `rocketsim-cli run design.ork --simulation K` flies.
#include <string>
#include <vector>

#include "designer/formats/ork_import.h"
#include "simcore/flight/vehicle.h"

namespace designer {

class MotorDatabase;

struct OrkCase {
    simcore::SimulationCase simulation; ///< ready for simcore::simulateFlight
    Rocket design;                      ///< the design with the chosen configuration mounted
    OrkImport import;                   ///< everything read from the file
    int simulationIndex = 0;            ///< 1-based index of the stored simulation used (0 = none)
    int configurationIndex = -1;        ///< into import.configurations
    std::string simulationName;
    /// The import's warnings plus those of building the vehicle tables.
    std::vector<std::string> warnings;
};

/// Import `path` and build the case of stored simulation `simulationIndex`
/// (counting from 1, as `--simulation K`). 0 = no stored simulation: the
/// default motor configuration, a 1 m vertical rail at sea level, no wind,
/// the standard atmosphere (also used when the file stores no simulation).
/// Throws OrkError for an unreadable file and std::invalid_argument (naming
/// the file) for an index out of range or a design that cannot fly.
OrkCase loadOrkCase(const std::string& path, int simulationIndex = 1, const MotorDatabase* motors = nullptr);

/// The same from an already imported file (`name` is used in messages).
OrkCase makeOrkCase(OrkImport imp, const std::string& name, int simulationIndex);

} // namespace designer
