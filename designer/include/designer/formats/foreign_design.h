#pragma once
// Designs read from other programs' files (RockSim .rkt, RASAero II .CDX1):
// the designer's Rocket with the first stored simulation's motors mounted,
// that simulation's launch conditions, the other program's own figures
// (per-component masses and CGs, the rocket's CP, launch mass and CG,
// apogee) for comparison, and warnings for everything that could not be
// carried over. Nothing is dropped silently.
#include <stdexcept>
#include <string>
#include <vector>

#include "designer/model/components.h"
#include "simcore/flight/vehicle.h"

namespace designer {

/// A file that cannot be read. what() reads "<file>:<line>: <element>: <message>".
class ForeignFileError : public std::runtime_error {
public:
    ForeignFileError(std::string file, int line, std::string element, const std::string& message);
    const std::string& file() const { return mFile; }
    int line() const { return mLine; }
    const std::string& element() const { return mElement; }

private:
    std::string mFile;
    int mLine;
    std::string mElement;
};

/// RockSim's own mass figures of one component (CalcMass, CalcCG).
struct ForeignComponentFigures {
    ComponentId id = 0;      ///< the component made from it (0 = not carried over as a component)
    std::string name;        ///< the file's <Name>
    std::string element;     ///< "NoseCone", "Ring", ...
    int line = 0;            ///< of the element
    double mass = -1.0;      ///< kg, RockSim's computed mass (< 0 = not stored)
    double cg = -1.0;        ///< m from the component's own fore end (< 0 = not stored)
    bool overridden = false; ///< RockSim flew KnownMass/KnownCG instead (UseKnownCG)
};

/// The motor of one stage in a stored simulation.
struct ForeignStageMotor {
    int stage = 0; ///< into Rocket::stages (0 = top)
    std::string manufacturer;
    std::string designation;
    double ejectionDelay = -1.0; ///< s, < 0 = none / plugged
    ComponentId mount = 0;       ///< the mount it goes into (0 = none found)
    bool resolved = false;       ///< found in the motor database
};

/// One simulation stored in the file with the other program's results.
struct ForeignSimulation {
    std::string name;
    std::vector<ForeignStageMotor> motors;
    simcore::LaunchSite site;
    double windSpeed = 0.0;              ///< m/s (the other program's average wind)
    double launchMass = -1.0;            ///< kg, total at lift-off (< 0 = not stored)
    double launchCg = -1.0;              ///< m from the nose tip (< 0 = not stored)
    double maxAltitude = -1.0;           ///< m above the launch site (< 0 = not stored)
    double maxVelocity = -1.0;           ///< m/s
    std::vector<double> stageLaunchMass; ///< RASAero: kg of the stack down to stage i (motors included)
    std::vector<double> stageLaunchCg;   ///< RASAero: m from the nose tip, same stacks
};

struct ForeignImport {
    std::string format;       ///< "RockSim" or "RASAero II"
    std::string fileVersion;  ///< the file's <FileVersion>
    Rocket design;            ///< the first simulation's motors mounted
    simcore::LaunchSite site; ///< the first simulation's (RASAero: the file's launch site)
    double windSpeed = 0.0;   ///< m/s
    std::vector<ForeignSimulation> simulations;
    std::vector<ForeignComponentFigures> figures;
    double referenceCp = -1.0;              ///< m from the nose tip: RockSim's Barrowman CP of the whole rocket
    double referenceCpRockSim = -1.0;       ///< m: RockSim's own CP method
    std::vector<std::string> missingMotors; ///< "Apogee E6": named in the file, not in the motor database
    std::vector<std::string> warnings;      ///< "<file>:<line>: <element>: <message>"
};

} // namespace designer
