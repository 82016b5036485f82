#include "designer/formats/foreign_design.h"

#include "designer/physics/vehicle_tables.h"

namespace designer {

ForeignFileError::ForeignFileError(std::string file, int line, std::string element, const std::string& message)
    : std::runtime_error(
          file + ":" + std::to_string(line) + ": " + (element.empty() ? "" : "<" + element + ">: ") + message),
      mFile(std::move(file)),
      mLine(line),
      mElement(std::move(element))
{
}

simcore::SimulationCase foreignCase(
    const ForeignImport& imp, const std::string& name, std::vector<std::string>* warnings)
{
    simcore::SimulationCase sc;
    // Measured static thrust curves: the propellant leaves with the rocket's
    // velocity, m dv/dt = F (as RockSim, RASAero and OpenRocket fly them).
    sc.settings.massFlow = simcore::MassFlowForm::Velocity;
    sc.site = imp.site;
    if (imp.windSpeed > 0.0) {
        // Both programs give one average speed with no direction: a wind
        // from the north, constant with height (the launch rail's azimuth
        // is 0 as well, so the rocket weathercocks into it).
        sc.wind.name = imp.format + " average wind";
        sc.wind.altitude = {0.0};
        sc.wind.east = {0.0};
        sc.wind.north = {imp.windSpeed};
        sc.wind.up = {0.0};
    }
    std::vector<std::string> local;
    std::vector<std::string>* w = warnings ? warnings : &local;
    try {
        sc.vehicle = buildVehicle(imp.design, VehicleTableOptions{}, w);
    } catch (const std::invalid_argument& e) {
        throw std::invalid_argument(name + ": " + e.what());
    }
    return sc;
}

} // namespace designer
