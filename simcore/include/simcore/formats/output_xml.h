#pragma once
// SimulationOutput.xml, the original system's result file
// (a sample: tests/data/crs/SimulationOutput-sample.xml):
//   SimulationOutput{Version, Time, Function, Runs{Run{Number,
//     FlightStats{Apogee "e, n, z;", Landing "e, n, z;", Events "t1, t2, ...;",
//                 AscentTime},
//     FlightData{Time "t...;", Position "e...; n...; z...;"}}}}
// Run Number = run id + 1: Number 1 is the nominal flight (the CSV's ID_STR
// 0), as in the sample. Positions are offset by the site's Eastings /
// Northings, altitude above the launch site. Events: the times of body 0's
// separation, apogee, deployments, then its landing. The long form adds per
// sample Velocity, Attitude (w, x, y, z), AngularVelocity, Acceleration,
// Thrust, Drag, NormalForce, Mass, Mach, AngleOfAttack. This project also
// writes Phase (EVENT_INT) and, for two-stage flights, one Body element per
// extra body (Name, FlightStats, FlightData); see docs/formats.md.
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "simcore/core/atomic_file.h"
#include "simcore/ensemble/ensemble.h"
#include "simcore/flight/flight.h"
#include "simcore/core/input_error.h"

namespace simcore {

struct OutputXmlOptions {
    bool longForm = false;                   ///< the original's ShortData = false
    std::string function = "OneStageFlight"; ///< written as <Function>
    double siteEast = 0.0, siteNorth = 0.0;  ///< added to every position
    /// Written as <Time>; empty by default so that equal runs give
    /// byte-identical files.
    std::string timeStamp;
};

/// Streaming, atomic writer: begin(), addRun() per run, finish().
/// Destroyed without finish(), it leaves nothing behind.
class SimulationOutputWriter {
public:
    /// Creates the temporary file; throws std::runtime_error naming the file.
    SimulationOutputWriter(const std::string& path, OutputXmlOptions opt);
    ~SimulationOutputWriter();
    SimulationOutputWriter(const SimulationOutputWriter&) = delete;
    SimulationOutputWriter& operator=(const SimulationOutputWriter&) = delete;

    void begin();
    /// `runId` 0 = nominal; written as Number runId + 1.
    void addRun(int runId, const FlightResult& r);
    void finish();

private:
    void flushBuffer(bool force);
    std::unique_ptr<AtomicFile> mFile;
    OutputXmlOptions mOpt;
    std::string mBuffer;
    bool mBegun = false;
};

/// One body of one run, as read back.
struct OutputBody {
    std::string name; ///< "" for the run's main body (the original has no name)
    Eigen::Vector3d apogee = Eigen::Vector3d::Zero(), landing = Eigen::Vector3d::Zero();
    std::vector<double> events;
    double ascentTime = 0.0;
    std::vector<double> time;
    std::vector<Eigen::Vector3d> position;
    std::vector<int> phase; ///< from <Phase>, else derived from the events
};

struct OutputRun {
    int number = 0;                 ///< as written (1 = nominal)
    std::vector<OutputBody> bodies; ///< main body first
};

struct SimulationOutput {
    std::string version, time, function;
    std::vector<OutputRun> runs;
};

/// Read a SimulationOutput.xml (the original's or ours). Throws InputError.
SimulationOutput readSimulationOutput(const std::string& path);
SimulationOutput parseSimulationOutput(const std::string& xmlText, const std::string& fileName);

/// Read trajectories from either a trajectory CSV or a SimulationOutput.xml
/// (told apart by content: XML starts with '<'). Throws InputError.
TrackSet readTrackFile(const std::string& path);

/// Tracks of a read output: run id = Number - 1; stage name = the body's
/// name, or `mainName` ("SingleStage") for the main body; distance computed.
TrackSet tracksFromOutput(const SimulationOutput& out, const std::string& mainName = "SingleStage");

} // namespace simcore
