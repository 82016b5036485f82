#pragma once
// Export of a project to the original system's SimulationInput.xml.
#include <string>
#include <vector>

#include "designer/model/project.h"
#include "simcore/formats/crs_io.h"

namespace designer {

/// The project as the original system's SimulationInput.xml content
/// (OneStage/TwoStage Flight or Monte by `monteCarlo`; more than two stages
/// throw std::invalid_argument). Write it with simcore::writeSimulationInput,
/// which reports what the format cannot hold; `warnings` also receives what
/// the export changes (the mass-flow form).
simcore::SimulationInput toSimulationInput(const Project& p, bool monteCarlo = false, long iterations = 1,
    int scenario = -1, std::vector<std::string>* warnings = nullptr);

} // namespace designer
