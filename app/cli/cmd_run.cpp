// rocketsim-cli run: fly a nominal flight or a Monte Carlo ensemble and
// write the output XML, the trajectory CSV and the JSON summary. See
// docs/cli.md for the options, exit codes and summary keys.
#include <cstdio>
#include <exception>
#include <fstream>
#include <memory>
#include <optional>
#include <stdexcept>

#include "args.h"
#include "commands.h"
#include "designer/formats/design_file.h"
#include "run_context.h"
#include "simcore/core/atomic_file.h"
#include "simcore/formats/csv.h"
#include "simcore/core/input_error.h"
#include "simcore/formats/output_xml.h"
#include "simcore/formats/wind_io.h"
#include "weather_cli.h"

namespace cli {

namespace {

const char* kRunUsage =
    "Usage: rocketsim-cli run INPUT [options]\n"
    "  INPUT                 SimulationInput.xml (the original system's input file), a design\n"
    "                        file (.rsim) or an OpenRocket file (.ork)\n"
    "  --runs N              1 = the nominal flight alone; N > 1 = Monte Carlo ensemble of N runs\n"
    "                        (run 0 is the nominal). Default: the input's Function and\n"
    "                        NumberOfIterations\n"
    "  --seed S              random seed of the ensemble\n"
    "  --threads T           worker threads of the ensemble (0 = all cores)\n"
    "  --xml F               write SimulationOutput.xml\n"
    "  --csv F               write the trajectory CSV\n"
    "  --summary F           write the JSON summary ('-' or /dev/stdout: standard output)\n"
    "  --uncertainty F       uncertainty XML for the ensemble (default: the original's defaults)\n"
    "  --wind F              replace the input's wind profile (WindProfile XML or wind CSV)\n"
    "  --weather F           fly in a weather file's wind and atmosphere (GRIB2, netCDF, sounding,\n"
    "                        Open-Meteo; docs/weather.md) at the design's site or --site LAT,LON\n"
    "  --time T --member K   the weather's UTC time (YYYY-MM-DDTHH:MMZ) and member; an ensemble draws a\n"
    "                        member per run unless --member is given\n"
    "  --time-window T0,T1   an ensemble's runs launch at times uniform in [T0, T1]\n"
    "  --simulation K        stored simulation of an OpenRocket input (1-based)\n"
    "  --mass-flow velocity|momentum   the burn's equation: velocity = m dv/dt = F (default for\n"
    "                        .rsim and .ork), momentum = dP/dt = F (default for SimulationInput.xml,\n"
    "                        the original core's; adds |dm/dt| v of thrust during the burn)\n"
    "  --long                long-form output XML (velocities, attitude, forces per sample)\n"
    "  --quiet               no progress or result lines on stderr\n"
    "  --shard K/M --out-shard F   fly slice K of M of the ensemble into a shard file (see 'merge')\n"
    "Exit status: 0 success, 1 the flight failed, 2 bad usage or bad input.\n";

bool isStdout(const std::string& path) { return path == "-" || path == "/dev/stdout"; }

// An output destination: standard output, a device (written directly) or
// a regular file (written atomically).
class Output {
public:
    explicit Output(const std::string& path) : mPath(path)
    {
        if (isStdout(path))
            return;
        if (path.rfind("/dev/", 0) == 0) {
            mDevice.open(path, std::ios::binary);
            if (!mDevice)
                throw std::runtime_error(path + ": cannot open for writing");
            return;
        }
        mFile = std::make_unique<simcore::AtomicFile>(path);
    }
    void write(const std::string& text)
    {
        if (isStdout(mPath)) {
            mPending = text;
        } else if (mDevice.is_open()) {
            mPending = text;
        } else {
            mFile->stream().write(text.data(), static_cast<std::streamsize>(text.size()));
        }
    }
    void commit()
    {
        if (isStdout(mPath)) {
            std::fwrite(mPending.data(), 1, mPending.size(), stdout);
            std::fflush(stdout);
        } else if (mDevice.is_open()) {
            mDevice << mPending;
            mDevice.flush();
        } else {
            mFile->commit();
        }
    }

private:
    std::string mPath, mPending;
    std::ofstream mDevice;
    std::unique_ptr<simcore::AtomicFile> mFile;
};

int inputError(const std::string& what)
{
    std::fprintf(stderr, "rocketsim-cli run: %s\n", what.c_str());
    return 2;
}

} // namespace

int cmdRun(const Args& args)
{
    const ParsedArgs a = parseArgs(args,
        {"runs", "seed", "threads", "xml", "csv", "summary", "uncertainty", "wind", "simulation", "mass-flow",
            // the launch day's weather (weather_cli.h)
            "weather", "site", "time", "member", "time-window",
            // the ensemble's distribution over processes (shard_distribution.h)
            "shard", "out-shard",
            // ground polygons for the landing probabilities (ensembles)
            "keep-out", "recovery-area"},
        {"long", "help", "quiet"});
    if (a.has("help")) {
        std::fputs(kRunUsage, stdout);
        return 0;
    }
    if (a.positional.size() != 1)
        throw UsageError(a.positional.empty() ? "missing INPUT (see 'rocketsim-cli run --help')"
                                              : "expected one INPUT, got " + std::to_string(a.positional.size()));
    const long simulation = a.getInt("simulation", 0);
    if (simulation < 0)
        throw UsageError("--simulation: expected a number >= 1");
    std::optional<long> runsOpt;
    if (a.has("runs")) {
        runsOpt = a.getInt("runs", 1);
        if (*runsOpt < 1)
            throw UsageError("--runs: expected a number >= 1");
    }
    if (a.has("threads") && a.getInt("threads", 0) < 0)
        throw UsageError("--threads: expected a number >= 0");
    (void)a.getInt("seed", 0); // checked here so that a bad seed is a usage error for every branch
    (void)massFlowOption(a);   // likewise, before the input is read

    // --- input ---
    LoadedInput in;
    try {
        in = loadInput(a.positional[0], static_cast<int>(simulation));
        if (auto w = a.get("wind")) {
            const simcore::WindProfile wind = simcore::readWindProfile(*w);
            const auto problems = simcore::validateWindProfile(wind);
            if (!problems.empty())
                throw simcore::InputError(*w, 0, "", problems.front());
            simcore::applyWindProfile(in.sc, wind, false);
            in.warnings.push_back("wind profile replaced by " + *w);
        }
        applyWeatherOptions(a, in.sc, in.warnings);
        applyMassFlowOption(a, in);
    } catch (const simcore::InputError& e) {
        return inputError(e.what());
    } catch (const std::runtime_error& e) {
        return inputError(e.what());
    }
    if (auto u = a.get("uncertainty"))
        in.uncertaintyPath = *u;
    if (a.has("long"))
        in.shortData = false;

    const long runs = runsOpt ? *runsOpt : (in.monteCarlo ? std::max(1L, in.iterations) : 1L);
    if (runs > 1 || a.has("shard")) // a shard of a 1-run ensemble is still a shard
        return runEnsemble(in, a, runs);

    // --- the nominal flight ---
    const auto problems = simcore::validateCase(in.sc);
    if (!problems.empty()) {
        std::string msg = in.path + ": the vehicle tables are inconsistent:";
        for (const std::string& p : problems)
            msg += "\n  " + p;
        return inputError(msg);
    }
    simcore::FlightResult r;
    try {
        r = simcore::simulateFlight(in.sc);
    } catch (const std::invalid_argument& e) {
        return inputError(in.path + ": " + e.what());
    }

    simcore::Json summary = simcore::Json::object();
    summary["input"] = in.path;
    summary["kind"] = in.kind;
    summary["function"] = in.function;
    summary["mass_flow"] = designer::massFlowFormName(in.sc.settings.massFlow);
    summary["runs"] = 1;
    summary["status"] = r.status == simcore::FlightStatus::Ok ? "ok" : "failed";
    simcore::Json site = simcore::Json::object();
    site["east_m"] = in.sc.site.east;
    site["north_m"] = in.sc.site.north;
    site["altitude_m"] = in.sc.site.altitude;
    summary["site"] = std::move(site);
    summary["nominal"] = nominalSummary(r);
    simcore::Json warnings = simcore::Json::array();
    for (const std::string& w : in.warnings)
        warnings.push(w);
    summary["warnings"] = std::move(warnings);
    const std::string summaryText = summary.dump(2) + "\n";

    const auto xmlPath = a.get("xml");
    const auto csvPath = a.get("csv");
    auto summaryPath = a.get("summary");
    if (!xmlPath && !csvPath && !summaryPath)
        summaryPath = "-"; // nothing asked for: show the summary

    if (r.status != simcore::FlightStatus::Ok) {
        std::fprintf(
            stderr, "rocketsim-cli run: %s: the flight failed: %s\n", in.path.c_str(), r.failureReason.c_str());
        if (summaryPath) {
            Output out(*summaryPath);
            out.write(summaryText);
            out.commit();
        }
        return 1;
    }

    // --- outputs: all written first, then moved into place ---
    try {
        std::unique_ptr<simcore::SimulationOutputWriter> xml;
        std::unique_ptr<simcore::TrajectoryCsvWriter> csv;
        std::unique_ptr<Output> sum;
        if (xmlPath) {
            simcore::OutputXmlOptions opt;
            opt.longForm = !in.shortData;
            opt.function = !in.function.empty()   ? in.function
                : in.sc.vehicle.stages.size() > 1 ? "TwoStageFlight"
                                                  : "OneStageFlight";
            opt.siteEast = in.sc.site.east;
            opt.siteNorth = in.sc.site.north;
            xml = std::make_unique<simcore::SimulationOutputWriter>(*xmlPath, opt);
            xml->begin();
            xml->addRun(0, r);
        }
        if (csvPath) {
            csv = std::make_unique<simcore::TrajectoryCsvWriter>(*csvPath);
            csv->addRun(0, r, in.sc.site);
        }
        if (summaryPath) {
            sum = std::make_unique<Output>(*summaryPath);
            sum->write(summaryText);
        }
        if (xml)
            xml->finish();
        if (csv)
            csv->finish();
        if (sum)
            sum->commit();
    } catch (const std::exception& e) {
        return inputError(e.what());
    }
    if (!a.has("quiet"))
        std::fprintf(stderr,
            "rocketsim-cli run: nominal flight: apogee %.2f m at %.2f s, landing at %.1f s, %.1f m east, %.1f m "
            "north\n",
            r.summary.apogee, r.summary.apogeeTime, r.summary.landingTime, r.summary.landingEast,
            r.summary.landingNorth);
    return 0;
}

} // namespace cli
