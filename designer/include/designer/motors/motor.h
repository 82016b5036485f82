#pragma once
// Rocket motors: reading thrust-curve files (RASP .eng, RockSim .rse) into
// simcore::MotorCurve and the quantities derived from a curve (impulse,
// class, mass and centre of gravity against time, ejection time).
//
// Mass model (as OpenRocket and RASP): the propellant mass falls in
// proportion to the impulse delivered so far, from loadedMass at ignition to
// dryMass at burnout. The casing's CG is the motor's middle; the
// propellant's CG is the middle too unless the file gives it (.rse `cg`).
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "simcore/flight/motor_curve.h"
#include "simcore/flight/vehicle.h"

namespace designer {

/// A malformed motor file. what() reads "<file>:<line>: <field>: <message>".
class MotorFileError : public std::runtime_error {
public:
    MotorFileError(std::string file, int line, std::string field, const std::string& message);
    const std::string& file() const { return mFile; }
    int line() const { return mLine; }
    const std::string& field() const { return mField; }

private:
    std::string mFile;
    int mLine;
    std::string mField;
};

/// Parse RASP .eng text (one or more motors). `fileName` is used in errors
/// and stored in MotorCurve::sourceFile. If `problems` is null the first bad
/// motor throws MotorFileError; otherwise bad motors are skipped and one
/// message per skipped motor is appended.
std::vector<simcore::MotorCurve> parseEng(
    std::string_view text, const std::string& fileName, std::vector<std::string>* problems = nullptr);
/// Parse RockSim .rse XML text (one or more `engine` elements); same rules.
std::vector<simcore::MotorCurve> parseRse(
    std::string_view text, const std::string& fileName, std::vector<std::string>* problems = nullptr);
/// Read a .eng or .rse file (chosen by extension, else by content). Throws
/// MotorFileError (unreadable file: line 0).
std::vector<simcore::MotorCurve> loadMotorFile(const std::string& path, std::vector<std::string>* problems = nullptr);

/// Check a curve's consistency; returns problems (empty = valid).
std::vector<std::string> validateMotor(const simcore::MotorCurve& m);

/// Total impulse, N s (trapezoidal integral of the curve).
double totalImpulse(const simcore::MotorCurve& m);
/// Impulse delivered from ignition to time t, N s.
double impulseAt(const simcore::MotorCurve& m, double t);
/// Burn time: time of the last point with non-zero thrust followed by the
/// curve's end (the last sample's time), s.
double burnTime(const simcore::MotorCurve& m);
/// Average thrust over the burn, N (= total impulse / burn time).
double averageThrust(const simcore::MotorCurve& m);
/// Peak thrust, N.
double peakThrust(const simcore::MotorCurve& m);
/// NAR/CAR impulse class of a total impulse: "1/8A", "1/4A", "1/2A", "A"
/// (1.26..2.5 N s) ... "O" (20 480..40 960 N s), continuing with "P".. above.
/// Boundaries belong to the lower class (2.5 N s is an A).
std::string impulseClass(double totalImpulseNs);
/// Thrust at time t (linear between samples, 0 outside the curve), N.
double thrustAt(const simcore::MotorCurve& m, double t);

/// State of a motor at a time after ignition (input: curve and time).
struct MotorState {
    double thrust = 0.0;         ///< N
    double mass = 0.0;           ///< kg, casing + remaining propellant
    double propellantMass = 0.0; ///< kg remaining
    double cg = 0.0;             ///< m from the motor's forward end
    double impulse = 0.0;        ///< N s delivered so far
    /// Moments of inertia about the motor's own CG as a solid cylinder of the
    /// motor's size (OpenRocket's approximation), kg m^2.
    double axialInertia = 0.0, transverseInertia = 0.0;
};
MotorState motorState(const simcore::MotorCurve& m, double t);
/// Shorthands for motorState(m, t).mass / .cg.
double motorMass(const simcore::MotorCurve& m, double t);
double motorCg(const simcore::MotorCurve& m, double t);

/// The ejection charge as a deployment event: it fires `delay` seconds
/// after burnout. A plugged motor or a negative / NaN delay never fires.
struct MotorEjection {
    bool fires = false;
    double burnoutTime = 0.0; ///< s after ignition
    double delay = 0.0;       ///< s
    double time = 0.0;        ///< s after ignition, burnoutTime + delay
    /// False when `delay` is not one the motor is sold with (a warning, not
    /// an error: delays can be drilled).
    bool listedDelay = true;
};
MotorEjection motorEjection(const simcore::MotorCurve& m, double delay);
/// A canopy that opens at motor ejection (simcore's BurnoutDelay trigger).
simcore::Parachute ejectionDeployment(std::string name, double cdA, const MotorEjection& ej);

/// "C6-5" -> "C6"; "I59WN-P" -> "I59WN"; "H180-SK" unchanged. The trailing
/// "-<digits>" or "-P" (a delay) is removed.
std::string stripDelaySuffix(const std::string& designation);
/// Upper case without spaces, '_' or '.': the key for designation matching.
std::string normalizeDesignation(const std::string& designation);

} // namespace designer
