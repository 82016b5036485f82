// Loading any supported input of 'run' into a SimulationCase.
#include <algorithm>
#include <cctype>
#include <stdexcept>
#include <string>
#include <vector>

#include "run_context.h"
#include "designer/formats/design_file.h"
#include "designer/formats/ork_case.h"
#include "simcore/formats/crs_io.h"
#include "simcore/core/input_error.h"
#include "simcore/ensemble/uncertainty.h"

namespace cli {

namespace {

std::string lowerExtension(const std::string& path)
{
    const auto slash = path.find_last_of('/');
    const auto dot = path.find_last_of('.');
    if (dot == std::string::npos || (slash != std::string::npos && dot < slash))
        return "";
    std::string e = path.substr(dot);
    std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return e;
}

} // namespace

LoadedInput loadInput(const std::string& path, int simulation)
{
    LoadedInput in;
    in.path = path;
    const std::string ext = lowerExtension(path);

    if (ext == ".rsim") {
        // Design branch (designer engineer): the design's own site, wind,
        // atmosphere and settings (the burn in m dv/dt = F unless the file
        // says momentum); `simulation` K > 0 picks scenario K.
        const designer::Design d = designer::loadDesign(path);
        in.kind = "design";
        int scenario = -1;
        if (simulation > 0) {
            if (simulation > static_cast<int>(d.scenarios.size()))
                throw simcore::InputError(path, 0, "Scenarios",
                    "--simulation " + std::to_string(simulation) + ": the design has " +
                        std::to_string(d.scenarios.size()) + " scenario(s)");
            scenario = simulation - 1;
        }
        try {
            in.sc = d.simulationCase(scenario, &in.warnings);
        } catch (const std::invalid_argument& e) {
            throw simcore::InputError(path, 0, "Rocket", e.what());
        }
        if (d.hasUncertainty || scenario >= 0)
            in.uncertainty = d.uncertaintyFor(scenario);
        in.design = std::make_shared<const designer::Design>(d);
        in.scenario = scenario;
        return in;
    }
    if (ext == ".ork") {
        designer::OrkCase oc = designer::loadOrkCase(path, simulation);
        in.kind = "ork";
        in.sc = std::move(oc.simulation);
        in.warnings = std::move(oc.warnings);
        return in;
    }

    // Everything else must be the original system's SimulationInput.xml
    // (the reader checks the root element and names the file otherwise).
    // Its tables fly dP/dt = F (the reader's FlightSettings default), what
    // the original core made of them.
    const simcore::SimulationInput si = simcore::readSimulationInput(path);
    in.kind = "crs";
    in.sc = si.sc;
    in.function = simcore::crsFunctionName(si.function);
    in.monteCarlo = simcore::isMonteCarlo(si.function);
    in.iterations = si.iterations;
    in.shortData = si.shortData;
    if (simulation > 0)
        in.warnings.push_back("--simulation applies to OpenRocket inputs only; ignored for " + path);
    return in;
}

std::optional<simcore::MassFlowForm> massFlowOption(const ParsedArgs& args)
{
    const auto v = args.get("mass-flow");
    if (!v)
        return std::nullopt;
    const auto form = designer::massFlowFormFromName(*v);
    if (!form)
        throw UsageError("--mass-flow: expected velocity or momentum, got '" + *v + "'");
    return form;
}

void applyMassFlowOption(const ParsedArgs& args, LoadedInput& in)
{
    const auto form = massFlowOption(args);
    if (!form || *form == in.sc.settings.massFlow)
        return;
    in.warnings.push_back(std::string("mass flow: ") + designer::massFlowFormName(*form) +
        " (--mass-flow) instead of the input's " + designer::massFlowFormName(in.sc.settings.massFlow));
    in.sc.settings.massFlow = *form;
}

} // namespace cli
