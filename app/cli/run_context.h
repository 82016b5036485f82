#pragma once
// What the 'run' command shares between its parts: loading any supported
// input into a SimulationCase (input_loader.cpp), the nominal JSON summary
// (summary_json.cpp) and the Monte Carlo branch (ensemble_cli.cpp).
#include <string>
#include <vector>

#include "args.h"
#include "simcore/flight.h"
#include "simcore/json.h"

namespace cli {

struct LoadedInput {
    std::string path;
    std::string kind;              ///< "crs" (SimulationInput.xml), "design" (.rsim), "ork"
    simcore::SimulationCase sc;    ///< the nominal case
    std::string function;          ///< CRS Function (OneStageFlight, ...); "" for designs
    bool monteCarlo = false;       ///< the input itself asks for a Monte Carlo ensemble
    long iterations = 1;           ///< the input's NumberOfIterations (Monte functions)
    bool shortData = true;         ///< CRS ShortData: short or long output XML
    std::string uncertaintyPath;   ///< uncertainty file to use ("" = the design's own or the defaults)
    std::vector<std::string> warnings;
};

/// Load a SimulationInput.xml, a design file (.rsim) or an OpenRocket file
/// (.ork; `simulation` = the 1-based stored simulation whose conditions and
/// motor to use, 0 = the first). Throws simcore::InputError (or
/// std::runtime_error) naming the file, line and element.
LoadedInput loadInput(const std::string& path, int simulation);

/// The "nominal" object of the JSON summary (keys in docs/cli.md).
simcore::Json nominalSummary(const simcore::FlightResult& r);

/// The Monte Carlo branch of 'run': fly `runs` runs of `in` with the parsed
/// options (--runs --seed --threads --xml --csv --summary --uncertainty),
/// write the files asked for, return the exit status.
int runEnsemble(const LoadedInput& in, const ParsedArgs& args, long runs);

} // namespace cli
