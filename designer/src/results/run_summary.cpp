#include "designer/results/run_summary.h"

#include <algorithm>
#include <stdexcept>

#include "simcore/core/input_error.h"
#include "simcore/formats/crs_io.h"
#include "simcore/formats/wind_io.h"

namespace designer {

namespace {

// "site" and, when the project knows where it is, the geodetic position.
void addSite(simcore::Json& j, const PreparedRun& run)
{
    simcore::Json site = simcore::Json::object();
    site["east_m"] = run.sc.site.east;
    site["north_m"] = run.sc.site.north;
    site["altitude_m"] = run.sc.site.altitude;
    j["site"] = std::move(site);
    if (run.position) {
        j["site_lat_deg"] = run.position->latitudeDeg;
        j["site_lon_deg"] = run.position->longitudeDeg;
    }
}

simcore::Json warningsJson(const std::vector<std::string>& w)
{
    simcore::Json a = simcore::Json::array();
    for (const std::string& s : w)
        a.push(s);
    return a;
}

} // namespace

simcore::UncertaintySpec ensembleUncertainty(
    const OpenedInput& in, const std::string& uncertaintyFile, std::string* source)
{
    if (!uncertaintyFile.empty()) {
        if (source)
            *source = uncertaintyFile;
        return simcore::readUncertaintyFile(uncertaintyFile);
    }
    if (in.project.hasUncertainty || in.scenario >= 0) {
        if (source) {
            // Appended piecewise: GCC 12 gives a false -Wrestrict on "a" + s + "b".
            *source = "design (";
            source->append(in.path).append(")");
        }
        return in.project.uncertaintyFor(in.scenario);
    }
    if (source)
        *source = "default (paper Table 4 + original wind model)";
    return simcore::UncertaintySpec::paperDefaults();
}

PreparedRun prepareRun(const OpenedInput& in, const RunOptions& opt)
{
    const Project& p = in.project;
    PreparedRun run;
    run.path = in.path;
    run.kind = in.kind;
    run.function = p.imported ? simcore::crsFunctionName(p.imported->function) : "";
    run.shortData = p.imported ? p.imported->shortData : true;
    run.position = p.position;
    run.warnings = in.warnings;
    try {
        run.sc = p.flightCase(in.scenario, &run.warnings);
    } catch (const std::invalid_argument& e) {
        if (in.kind == "design")
            throw simcore::InputError(in.path, 0, "Rocket", e.what());
        throw std::invalid_argument(in.path + ": " + e.what());
    }
    if (!opt.windFile.empty()) {
        const simcore::WindProfile wind = simcore::readWindProfile(opt.windFile);
        const auto problems = simcore::validateWindProfile(wind);
        if (!problems.empty())
            throw simcore::InputError(opt.windFile, 0, "", problems.front());
        simcore::applyWindProfile(run.sc, wind, false);
        run.warnings.push_back("wind profile replaced by " + opt.windFile);
    }
    if (opt.massFlow && *opt.massFlow != run.sc.settings.massFlow) {
        run.warnings.push_back(std::string("mass flow: ") + massFlowFormName(*opt.massFlow) +
            " (--mass-flow) instead of the input's " + massFlowFormName(run.sc.settings.massFlow));
        run.sc.settings.massFlow = *opt.massFlow;
    }
    // Runs in all (the nominal run 0 among them): asked for, else the
    // project's ensemble when asked to fly it, else what a
    // SimulationInput.xml's Monte function asks for, else the nominal alone.
    if (opt.runs)
        run.runs = *opt.runs;
    else if (opt.ensemble)
        run.runs = p.ensemble.runs;
    else if (p.imported && simcore::isMonteCarlo(p.imported->function))
        run.runs = std::max(1L, p.imported->iterations);
    else
        run.runs = 1;
    if (run.runs < 1)
        throw std::invalid_argument("runs: must be at least 1");
    run.seed = opt.seed ? *opt.seed : p.ensemble.seed;
    run.threads = opt.threads;
    if (run.runs > 1 || opt.ensemble)
        run.uncertainty = ensembleUncertainty(in, opt.uncertaintyFile, &run.uncertaintySource);
    return run;
}

simcore::Json nominalRunSummary(const PreparedRun& run, const simcore::FlightResult& r)
{
    simcore::Json j = simcore::Json::object();
    j["input"] = run.path;
    j["kind"] = run.kind;
    j["function"] = run.function;
    j["mass_flow"] = massFlowFormName(run.sc.settings.massFlow);
    j["runs"] = 1;
    j["status"] = r.status == simcore::FlightStatus::Ok ? "ok" : "failed";
    addSite(j, run);
    j["nominal"] = simcore::nominalSummaryJson(r);
    j["warnings"] = warningsJson(run.warnings);
    return j;
}

simcore::Json ensembleRunSummary(const PreparedRun& run, const simcore::EnsembleResult& res,
    const simcore::FlightResult& nominal, const simcore::Json* safety)
{
    simcore::Json j = simcore::Json::object();
    j["input"] = run.path;
    j["runs"] = run.runs;
    j["seed"] = static_cast<double>(run.seed);
    j["threads"] = res.threads;
    j["uncertainty"] = run.uncertaintySource;
    j["mass_flow"] = massFlowFormName(run.sc.settings.massFlow);
    j["nominal"] = simcore::nominalSummaryJson(nominal);
    const simcore::Json e = simcore::ensembleSummaryJson(res);
    for (const auto& [k, v] : e.toObject())
        j[k] = v;
    j["wall_s"] = res.wallSeconds;
    j["runs_per_s"] = res.wallSeconds > 0 ? res.completed / res.wallSeconds : 0.0;
    addSite(j, run);
    if (safety)
        j["safety"] = *safety;
    j["warnings"] = warningsJson(run.warnings);
    return j;
}

simcore::Json runSummary(const OpenedInput& in, const RunOptions& options, const std::atomic<bool>* cancel)
{
    const PreparedRun run = prepareRun(in, options);
    if (run.runs > 1) {
        simcore::EnsembleOptions opt;
        opt.runs = run.runs;
        opt.seed = run.seed;
        opt.threads = run.threads;
        opt.keepTracks = false; // the summary needs only the run summaries
        opt.cancel = cancel;
        simcore::EnsembleResult res = simcore::runMonteCarlo(run.sc, run.uncertainty, opt);
        res.requested = run.runs;
        // The nominal flown on its own is bit-identical to run 0.
        simcore::FlightOptions fo;
        fo.cancel = nullptr;
        const simcore::FlightResult nominal = simcore::simulateFlight(run.sc, fo);
        return ensembleRunSummary(run, res, nominal);
    }
    const auto problems = simcore::validateCase(run.sc);
    if (!problems.empty()) {
        std::string msg = in.path + ": the vehicle tables are inconsistent:";
        for (const std::string& p : problems)
            msg += "\n  " + p;
        throw std::invalid_argument(msg);
    }
    simcore::FlightResult r;
    try {
        r = simcore::simulateFlight(run.sc);
    } catch (const std::invalid_argument& e) {
        throw std::invalid_argument(in.path + ": " + e.what());
    }
    return nominalRunSummary(run, r);
}

std::string summaryText(const simcore::Json& summary) { return summary.dump(2) + "\n"; }

} // namespace designer
