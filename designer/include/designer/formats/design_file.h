#pragma once
// The project's own design file (.rsim): an XML document
// <RocketSimDesign version="1"> holding the rocket, the launch site and
// conditions (atmosphere, wind profile, flight settings), the uncertainty
// settings of a Monte Carlo ensemble and named scenarios. Described in
// docs/formats.md, section "Design file".
//
// Saving is atomic and lossless: load -> save -> load gives the same model
// and the same bytes (numbers are written in their shortest exact form).
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "designer/model/components.h"
#include "simcore/formats/crs_io.h"
#include "simcore/ensemble/uncertainty.h"
#include "simcore/flight/vehicle.h"

namespace designer {

/// Where the stochastic wind model of the uncertainty comes from.
enum class WindModelSource {
    Paper, ///< the original's bundled model (UncertaintySpec::paperDefaults().wind)
    None,  ///< no stochastic wind
    File   ///< the wind model of an uncertainty XML file (`windModelFile`, relative to the design)
};

/// A named variation of the nominal problem.
struct Scenario {
    std::string name;
    std::string comment;
    bool overrideWind = false;
    simcore::WindProfile wind;     ///< replaces the design's wind when overrideWind
    bool parachuteFailure = false; ///< no canopy opens (BallisticFailure)
    /// Uncertainty inputs replaced in this scenario, by name: cd, cp, cn,
    /// firstChute, otherChutes, thrust, declinationDeg, azimuthDeg, mass,
    /// windSpeed, windDirectionDeg.
    std::vector<std::pair<std::string, simcore::NormalInput>> inputOverrides;
    bool overrideChuteFailure = false;
    std::vector<double> chuteFailureProbability;
    double windModelScale = -1.0; ///< >= 0 replaces StochasticWind::scale
    bool operator==(const Scenario&) const;
};

/// "velocity" (m dv/dt = F) or "momentum" (dP/dt = F): the names of
/// simcore::MassFlowForm in the design file and on the command line.
const char* massFlowFormName(simcore::MassFlowForm form);
/// The form named `name` (exactly as massFlowFormName writes it); nullopt
/// for anything else.
std::optional<simcore::MassFlowForm> massFlowFormFromName(const std::string& name);

/// The flight settings of a design: the flight core's defaults, except that
/// the burn is flown with m dv/dt = F (MassFlowForm::Velocity). A design's
/// motors are measured static thrust curves, whose thrust is the whole
/// reaction of the exhaust; the core's default dP/dt = F (the original's)
/// would add a forward force |dm/dt| v during the burn (+7 % apogee on an
/// Estes C6). Only the original's SimulationInput.xml keeps dP/dt = F.
simcore::FlightSettings designFlightSettings();

struct Design {
    Rocket rocket;
    simcore::LaunchSite site;
    simcore::AtmosphereSpec atmosphere;
    simcore::WindProfile wind;
    /// massFlow: Velocity unless the file says otherwise (files without the
    /// attribute, older than it, fly Velocity too).
    simcore::FlightSettings settings = designFlightSettings();
    /// Uncertainty (the stochastic wind matrices are not stored in the file:
    /// they come from `windModel`).
    bool hasUncertainty = false;
    simcore::UncertaintySpec uncertainty = simcore::UncertaintySpec::paperDefaults();
    WindModelSource windModel = WindModelSource::Paper;
    std::string windModelFile;
    std::vector<Scenario> scenarios;
    std::string fileName; ///< where it was loaded from (not saved)

    /// The nominal flight problem (or a scenario's, by index; -1 = none).
    /// Throws std::invalid_argument for a design that cannot fly.
    simcore::SimulationCase simulationCase(int scenario = -1, std::vector<std::string>* warnings = nullptr) const;
    /// The uncertainty of the nominal problem or a scenario.
    simcore::UncertaintySpec uncertaintyFor(int scenario = -1) const;
    /// Index of the scenario named `name`, -1 if none.
    int findScenario(const std::string& name) const;
};

/// Models equal as far as the file holds them (fileName ignored; the
/// uncertainty's wind matrices compared through windModel).
bool sameDesign(const Design& a, const Design& b);

/// Parse / load; throws simcore::InputError "FILE:LINE: element <X>: message"
/// for malformed XML, a wrong root or version, an unknown component, a
/// missing or bad attribute (negative length, NaN, ...) or a component
/// placed where it may not be.
Design parseDesign(const std::string& xmlText, const std::string& fileName);
Design loadDesign(const std::string& path);

/// Serialise; save writes atomically (simcore::AtomicFile) and throws
/// std::runtime_error on I/O failure.
std::string designToXml(const Design& d);
void saveDesign(const Design& d, const std::string& path);

/// The design as the original system's SimulationInput.xml content
/// (OneStage/TwoStage Flight or Monte by `monteCarlo`; more than two stages
/// throw std::invalid_argument). Write it with simcore::writeSimulationInput,
/// which reports what the format cannot hold.
simcore::SimulationInput toSimulationInput(const Design& d, bool monteCarlo = false, long iterations = 1,
    int scenario = -1, std::vector<std::string>* warnings = nullptr);

/// The numeric field of a component for an ensemble input
/// "component:<id or name>.<field>" (simcore::UncertainInput): `field` is a
/// number attribute of the component's element in the design file
/// (length, outerRadius, thickness, cantDeg, rootChord, span, cd, ...) or
/// placement.offset, massOverride.mass, massOverride.cg (the component's
/// mass / CG override, which must be set), surfaceRoughness, cdOverride.
/// nullptr if there is no such component or field; `problem` (optional)
/// then says which.
double* componentField(Design& d, const std::string& target, std::string* problem = nullptr);

/// "" if every "component:" input of `u` names an existing numeric field
/// of `d`, else a message naming the first that does not.
std::string componentInputsProblem(const Design& d, const simcore::UncertaintySpec& u);

/// The Monte Carlo case builder (simcore::EnsembleOptions::caseBuilder)
/// for the "component:" inputs of `u`: each run applies its drawn values to
/// a copy of `d` (scale: multiplies the field; offset: adds to it) and
/// re-builds the vehicle tables (scenario `scenario`); the rest of the
/// nominal case (site, wind, atmosphere, settings) is kept. Empty when `u`
/// has no component inputs. A perturbed design that cannot be built fails
/// its run with the reason.
std::function<simcore::SimulationCase(const simcore::SimulationCase&, const simcore::SampledInputs&)>
componentCaseBuilder(const Design& d, const simcore::UncertaintySpec& u, int scenario = -1);

/// The bundled example designs (resources/examples/*.rsim) directory.
std::string examplesDirectory();

} // namespace designer
