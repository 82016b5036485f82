#pragma once
// What the 'run' command shares between its parts: loading any supported
// input into a SimulationCase (input_loader.cpp), the nominal JSON summary
// (summary_json.cpp) and the Monte Carlo branch (ensemble_cli.cpp).
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "args.h"
#include "designer/formats/design_file.h"
#include "simcore/flight/flight.h"
#include "simcore/core/json.h"
#include "simcore/ensemble/montecarlo.h"
#include "simcore/ensemble/uncertainty.h"

namespace cli {

struct LoadedInput {
    std::string path;
    std::string kind;            ///< "crs" (SimulationInput.xml), "design" (.rsim), "ork"
    simcore::SimulationCase sc;  ///< the nominal case
    std::string function;        ///< CRS Function (OneStageFlight, ...); "" for designs
    bool monteCarlo = false;     ///< the input itself asks for a Monte Carlo ensemble
    long iterations = 1;         ///< the input's NumberOfIterations (Monte functions)
    bool shortData = true;       ///< CRS ShortData: short or long output XML
    std::string uncertaintyPath; ///< uncertainty file to use (--uncertainty); "" = none given
    /// The input's own uncertainty settings (a design file's, with the
    /// chosen scenario's overrides); used when no file is given.
    std::optional<simcore::UncertaintySpec> uncertainty;
    std::vector<std::string> warnings;
    /// A design input's model and scenario (-1 = none): the ensemble's
    /// "component:" inputs perturb it run by run.
    std::shared_ptr<const designer::Design> design;
    int scenario = -1;
};

/// Load a SimulationInput.xml, a design file (.rsim) or an OpenRocket file
/// (.ork; `simulation` = the 1-based stored simulation whose conditions and
/// motor to use, 0 = the first). Throws simcore::InputError (or
/// std::runtime_error) naming the file, line and element.
LoadedInput loadInput(const std::string& path, int simulation);

/// --mass-flow velocity|momentum: the burn's translational equation
/// (simcore::MassFlowForm) flown instead of the input's own (a
/// SimulationInput.xml: momentum, dP/dt = F as the original core; a design
/// or OpenRocket file: its setting, velocity unless a design says
/// otherwise). nullopt without the option; throws UsageError naming the
/// option for any other value.
std::optional<simcore::MassFlowForm> massFlowOption(const ParsedArgs& args);

/// Apply --mass-flow (if given) to `in`'s case, with a warning when it
/// changes the input's form.
void applyMassFlowOption(const ParsedArgs& args, LoadedInput& in);

/// The "nominal" object of the JSON summary (keys in docs/cli.md).
simcore::Json nominalSummary(const simcore::FlightResult& r);

/// The uncertainty an ensemble of `in` uses: --uncertainty FILE, else
/// in.uncertaintyPath, else the input's own settings, else the paper's
/// defaults. `source` (optional) receives a description for the summary.
simcore::UncertaintySpec ensembleUncertainty(const LoadedInput& in, const ParsedArgs& args, std::string* source);

/// Wire the "component:" inputs of `u` (if any) into `opt` as designer's
/// per-run case builder; throws simcore::InputError (naming `source`) when
/// the input is not a design or a target names no component field.
void useComponentInputs(
    const LoadedInput& in, const simcore::UncertaintySpec& u, const std::string& source, simcore::EnsembleOptions& opt);

/// The Monte Carlo branch of 'run': fly `runs` runs of `in` with the parsed
/// options (--runs --seed --threads --xml --csv --summary --uncertainty
/// --inputs-csv; --until-ci PCT: at most `runs`), write the files asked
/// for, return the exit status.
int runEnsemble(const LoadedInput& in, const ParsedArgs& args, long runs);

} // namespace cli
