// Loading any supported input of 'run' into a SimulationCase.
#include <algorithm>
#include <cctype>
#include <string>

#include "run_context.h"
#include "simcore/crs_io.h"
#include "simcore/input_error.h"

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

    if (ext == ".rsim" || ext == ".ork") {
        // design and .ork inputs: designer::... (the designer engineer fills
        // this branch: load the design / OpenRocket file, pick the stored
        // simulation `simulation`, build in.sc with kind "design" / "ork").
        in.kind = ext == ".rsim" ? "design" : "ork";
        throw simcore::InputError(path, 0, "",
                                  "unsupported input: " + std::string(ext == ".rsim" ? "design (.rsim)" : "OpenRocket (.ork)") +
                                      " files cannot be flown yet; use a SimulationInput.xml");
    }

    // Everything else must be the original system's SimulationInput.xml
    // (the reader checks the root element and names the file otherwise).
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

} // namespace cli
