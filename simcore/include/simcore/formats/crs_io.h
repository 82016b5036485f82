#pragma once
// The original system's (Cambridge Rocketry Simulator v3) input files:
// SimulationInput.xml (vehicle tables, launch settings, atmosphere and wind)
// and the Motor XML files of its motor library. Layout, codes and units are
// documented in docs/formats.md ("Original system formats").
//
// Stage layout of SimulationInput.xml (as the original GUI writes it):
//   single stage: INTAB_TR                 -> stages[0].stack ("SingleStage")
//   two stages:   INTAB_TR (whole rocket)  -> stages[0].stack ("UpperStage": body 0
//                                              continues as the upper stage)
//                 INTAB_BS (spent booster) -> stages[0].spent ("Booster")
//                 INTAB_US (upper stage)   -> stages[1].stack ("UpperStage")
//   StageTransition SeparationTime -> stages[0].separationTime,
//                   IgnitionDelay  -> stages[0].ignitionDelay.
#include <string>
#include <vector>

#include "simcore/core/input_error.h"
#include "simcore/flight/motor_curve.h"
#include "simcore/flight/vehicle.h"

namespace simcore {

/// The original's <Function>.
enum class CrsFunction { OneStageFlight, TwoStageFlight, OneStageMonte, TwoStageMonte };
const char* crsFunctionName(CrsFunction f);
bool isMonteCarlo(CrsFunction f);
int stageCount(CrsFunction f); ///< 1 or 2

/// ParachuteSwitchAltitude codes.
constexpr double kCrsDeployAtApogee = 1.0e6; ///< ">= 1e6": open at apogee
constexpr double kCrsNeverDeploy = -1.0;     ///< "< 0": never opens

/// Everything a SimulationInput.xml holds.
struct SimulationInput {
    std::string timeStamp; ///< <Time>, kept as text
    CrsFunction function = CrsFunction::OneStageFlight;
    bool shortData = true; ///< short (positions only) or long output XML
    long iterations = 1;   ///< NumberOfIterations (Monte functions)
    SimulationCase sc;     ///< vehicle, site, atmosphere (Table), wind, settings
};

/// Read a SimulationInput.xml. Throws InputError (file, line, element) on
/// any malformed, missing, non-finite or inconsistent value.
SimulationInput readSimulationInput(const std::string& path);
/// Same, from text; `fileName` is used in error messages.
SimulationInput parseSimulationInput(const std::string& xmlText, const std::string& fileName);

/// Write a SimulationInput.xml that readSimulationInput reads back to the
/// same SimulationInput (numbers are written exactly). What the format
/// cannot hold is approximated and reported in the returned warnings:
/// Mach-dependent CN/CP (written at Mach 0), a cdMach-only drag model
/// (tabulated against AoA with one Reynolds column), ApogeeDelay /
/// BurnoutDelay canopies (written as "at apogee"), more than two stages
/// (throws std::invalid_argument), the Standard Atmosphere (tabulated at the
/// wind's altitudes, or every 100 m to 10 km if there is no wind).
/// Written atomically; throws std::runtime_error on I/O failure.
std::vector<std::string> writeSimulationInput(const std::string& path, const SimulationInput& in);
/// Same, returning the text.
std::string formatSimulationInput(const SimulationInput& in, std::vector<std::string>* warnings = nullptr);

/// Read one of the original's Motor XML files (Name, Length, Diameter,
/// LoadedMass, DryMass, Time, Thrust; SI units). Throws InputError.
MotorCurve readMotorXml(const std::string& path);
MotorCurve parseMotorXml(const std::string& xmlText, const std::string& fileName);

} // namespace simcore
