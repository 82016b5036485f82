#include "designer/formats/ork_case.h"

#include <stdexcept>

#include "designer/motors/motor_database.h"
#include "designer/physics/vehicle_tables.h"

namespace designer {

OrkCase makeOrkCase(OrkImport imp, const std::string& name, int simulationIndex)
{
    OrkCase oc;
    const int nSims = static_cast<int>(imp.simulations.size());
    if (simulationIndex < 0 || simulationIndex > nSims)
        throw std::invalid_argument(name + ": simulation " + std::to_string(simulationIndex) +
            " does not exist (the file stores " + std::to_string(nSims) + " simulation" + (nSims == 1 ? "" : "s") +
            ", counted from 1)");
    oc.design = imp.design;
    oc.simulationIndex = simulationIndex;
    oc.configurationIndex = imp.defaultConfiguration;
    simcore::SimulationCase& sc = oc.simulation;
    // The motors are measured static thrust curves, so the propellant leaves
    // with the rocket's velocity and m dv/dt = F (OpenRocket's equation). The
    // flight core's default, the original's dP/dt = F, would add |dm/dt| v of
    // forward force during the burn: +8 m/s at a C6's burnout, +7 % apogee.
    sc.settings.massFlow = simcore::MassFlowForm::Velocity;
    if (simulationIndex > 0) {
        const OrkSimulation& s = imp.simulations[static_cast<std::size_t>(simulationIndex - 1)];
        oc.simulationName = s.name;
        if (s.configIndex >= 0)
            oc.configurationIndex = s.configIndex;
        sc.site = s.site;
        sc.wind = s.wind;
        sc.atmosphere = s.atmosphere;
        // OpenRocket's maximum time is a cut-off for its own simulation; a
        // flight that needs longer to land should still land here.
        if (s.maxTime > sc.settings.maxTime)
            sc.settings.maxTime = s.maxTime;
    } else {
        sc.site.railLength = 1.0;
        oc.simulationName = "default configuration";
    }
    if (oc.configurationIndex >= 0)
        applyMotorConfiguration(oc.design, imp, oc.configurationIndex);
    oc.warnings = imp.warnings;
    if (oc.configurationIndex >= 0) {
        for (const auto& m : imp.configurations[static_cast<std::size_t>(oc.configurationIndex)].motors)
            if (!m.resolved)
                oc.warnings.push_back(name + ": simulation '" + oc.simulationName + "' uses " + m.motor.manufacturer +
                    " " + m.motor.designation + ", which is not in the motor database: mount '" + m.mountName +
                    "' flies without it");
    }
    try {
        sc.vehicle = buildVehicle(oc.design, VehicleTableOptions{}, &oc.warnings);
    } catch (const std::invalid_argument& e) {
        throw std::invalid_argument(name + ": " + e.what());
    }
    oc.import = std::move(imp);
    return oc;
}

OrkCase loadOrkCase(const std::string& path, int simulationIndex, const MotorDatabase* motors)
{
    OrkImport imp = importOrk(path, motors);
    return makeOrkCase(std::move(imp), path, simulationIndex);
}

} // namespace designer
