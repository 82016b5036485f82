#pragma once
// The stochastic inputs of a Monte Carlo ensemble (the paper's Table 4 plus
// the original's stochastic wind model and a few extensions), the original
// uncertainty XML format, and the draw of one run's Dispersion.
//
// Conventions: a "multiplicative" input is N(1, sigma^2) and multiplies the
// nominal quantity; an "additive" one is N(0, sigma^2) and is added to it.
// Truncation (optional) rejects draws further than `bound` sigmas from the
// mean. Defaults are the paper's values (Table 4 / Uncertainty.xml).
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "simcore/ensemble/distribution.h"
#include "simcore/flight/dispersion.h"
#include "simcore/flight/vehicle.h"

namespace tinyxml2 {
class XMLElement;
}

namespace simcore {

class Rng;

/// One normally distributed input. sigma = 0 disables it.
struct NormalInput {
    double sigma = 0.0;
    bool truncated = false; ///< reject draws beyond `bound` sigmas
    double bound = 3.0;     ///< truncation bound, in sigmas

    NormalInput() = default;
    NormalInput(double s, bool t = false, double b = 3.0) : sigma(s), truncated(t), bound(b) {}
    bool active() const { return sigma > 0.0; }
};

/// The original system's stochastic wind model, per horizontal axis:
///   W'(h) = PHI(h) (Mu + E sqrt(Lambda) n),   n ~ N(0, I_K)
/// with PHI sampled at the altitudes `hScale` (H x K; in the original a
/// constant column plus 14 Gaussian radial basis functions centred 0..13 km,
/// 1000 m width, H = 121 altitudes to 11910 m). Independent n for east and
/// north. Below hScale.front() / above hScale.back() the end value is HELD
/// (the original extrapolated linearly above the top: a defect). W' is added
/// to the wind profile's FROM-vector (m/s).
struct StochasticWind {
    bool enabled = true;          ///< false: no stochastic wind even if the matrices are present
    std::vector<double> mu;       ///< K, the mean of the weights
    std::vector<double> hScale;   ///< H altitudes above the launch site, m, increasing
    Eigen::MatrixXd sigma;        ///< K x K covariance of the weights (kept for the file; sampling uses E, Lambda)
    Eigen::MatrixXd eigenvectors; ///< K x K, columns = eigenvectors E
    Eigen::VectorXd eigenvalues;  ///< K, Lambda (stored as a diagonal matrix in the file)
    Eigen::MatrixXd phi;          ///< H x K basis functions at hScale
    double scale = 1.0;           ///< multiplies the whole perturbation (extension; 1 = original)

    /// True when the model has consistent matrices (K >= 1, H >= 1).
    bool valid() const;
    bool active() const { return enabled && scale != 0.0 && valid(); }
    /// The perturbation at the hScale altitudes for one standard-normal
    /// vector n (size K): PHI (Mu + E sqrt(max(Lambda, 0)) n).
    Eigen::VectorXd perturbation(const Eigen::VectorXd& n) const;
};

/// How the drawn value of an UncertainInput acts on its target.
enum class InputMode {
    Scale, ///< multiplies the nominal value (a factor; clamped at 0)
    Offset ///< is added to the nominal value
};

/// One uncertain input beyond the paper's eleven (docs/statistics.md,
/// "Any input"). The target says what it perturbs:
///   cd, cp, cn, first_chute, other_chutes, thrust, mass (Scale; on top of
///     the paper's draw of the same quantity),
///   launcher.declination_deg, launcher.azimuth_deg (Offset, deg),
///   launcher.rail_length_m (Offset, m),
///   motor.impulse, motor.burn_time (Scale: total impulse and burn time
///     separately; the thrust during the burn scales by impulse / burn time),
///   motor.ignition_delay_s (Offset: the delay from separation to the next
///     stage's ignition),
///   motor.misalignment_deg, motor.misalignment_roll_deg (Offset, deg: the
///     thrust line's tilt from the body axis and the roll angle of the
///     direction it tilts to; e.g. uniform 0..360 for the latter),
///   recovery.deploy_delay_s (Offset: added to every canopy's delay; an
///     at-apogee canopy opens that long after apogee; negative sums are 0),
///   recovery.deploy_altitude_m (Offset: altitude-triggered canopies),
///   recovery.canopy_cd (Scale: every canopy's CdA),
///   component:<id or name>.<field> (a numeric field of a design's
///     component, e.g. component:Fins.cant_deg; applied by the case builder
///     of EnsembleOptions, i.e. by designer; mode chosen by the user).
/// Each input draws from its own stream, keyed by its name: adding or
/// removing another input never changes this one's draws.
struct UncertainInput {
    std::string name;   ///< unique; key of the sensitivity and CSV column
    std::string target; ///< what it perturbs (above)
    InputMode mode = InputMode::Offset;
    Distribution distribution;
};

/// Sets `mode` to a built-in target's fixed mode and returns true; false
/// for a component target (its mode is the input's own) or an unknown one.
bool builtinTargetMode(const std::string& target, InputMode& mode);
/// True for "component:<id or name>.<field>".
bool isComponentTarget(const std::string& target);
/// The built-in target names (for messages, the GUI and the docs).
std::vector<std::string> builtinTargets();

/// Everything uncertain in one ensemble. A default-constructed spec has the
/// paper's scalar values but no wind model (its matrices are empty); use
/// paperDefaults() for the complete defaults including the original's wind.
struct UncertaintySpec {
    std::string type = "Default";    ///< the file's <Type>
    NormalInput cd{0.2};             ///< drag coefficient, x   (file: CD)
    NormalInput cp{0.1};             ///< centre of pressure, x (file: CoP)
    NormalInput cn{0.1};             ///< normal-force coefficient, x (file: CN)
    NormalInput firstChute{0.1};     ///< CdA of the first canopy, x (file: CDd)
    NormalInput otherChutes{0.1};    ///< CdA of the other canopies, x (file: CDp)
    NormalInput thrust{0.01};        ///< whole thrust curve, x (file: Thrust)
    NormalInput declinationDeg{1.0}; ///< rail declination, + deg (file: LaunchDeclination)
    NormalInput azimuthDeg{
        1.0};              ///< rail azimuth, + deg (extension element LaunchAzimuth; the original never applied it)
    NormalInput mass{0.0}; ///< launch mass and inertia, x (extension: Mass)
    NormalInput windSpeed{0.0};        ///< scales the nominal wind profile, x (extension: WindSpeed)
    NormalInput windDirectionDeg{0.0}; ///< rotates the nominal wind profile, + deg (extension: WindDirection)
    StochasticWind wind; ///< the original's wind model (file: Mu HScale Sigma Eigenvectors Eigenvalues PHI)
    /// Probability that canopy i (index in each body's parachute list) fails
    /// to open; indices beyond the list use the last value; empty = never.
    std::vector<double> chuteFailureProbability; ///< (extension: ParachuteFailure)
    /// Inputs beyond the eleven, any distribution (extension: <Inputs>).
    std::vector<UncertainInput> inputs;
    /// Optional correlation between some of `inputs`, by name (extension:
    /// <Correlation>).
    InputCorrelation correlation;

    /// "" if the extension inputs and their correlation are usable, else a
    /// message naming the input at fault.
    std::string problem() const;
    /// Index of input `name` in `inputs`, -1 if none.
    int inputIndex(const std::string& name) const;

    /// The paper's defaults including the bundled wind model of the
    /// original's Uncertainty.xml.
    static UncertaintySpec paperDefaults();
    /// Nothing uncertain (every run = the nominal flight).
    static UncertaintySpec none();
};

/// What was drawn for one run: the Dispersion handed to the flight plus
/// the raw standard-normal draws of the scalar inputs (for sensitivity
/// statistics). Order of draws is fixed (see uncertainty.cpp) so that a
/// given (seed, run) always gives the same inputs.
struct SampledInputs {
    Dispersion dispersion;
    double cd = 1.0, cp = 1.0, cn = 1.0, firstChute = 1.0, otherChutes = 1.0, thrust = 1.0, mass = 1.0;
    double declinationDeg = 0.0, azimuthDeg = 0.0, windSpeed = 1.0, windDirectionDeg = 0.0;
    /// The value drawn for each UncertaintySpec::inputs entry (same order;
    /// after the Scale clamp); empty for the nominal run.
    std::vector<double> values;
    /// The stochastic wind model's standard normals (K east, then K north);
    /// empty when the model is off. They say how much of the spread the
    /// wind model explains.
    std::vector<double> windNormals;
    /// The weather member and launch time (UTC seconds) the run flew, when
    /// the case has a WeatherEnsemble (member -1: none).
    int weatherMember = -1;
    std::int64_t weatherTime = 0;
};

/// Apply the drawn inputs whose targets change the case's tables (motor.*,
/// recovery.*, launcher.rail_length_m) to `sc`; the others act through
/// in.dispersion. Component targets are the case builder's.
void applyCaseInputs(const UncertaintySpec& u, const SampledInputs& in, SimulationCase& sc);
/// True when applyCaseInputs has anything to do for `u`.
bool hasCaseInputs(const UncertaintySpec& u);

/// Draw one run's inputs. `nominal` supplies the wind profile (for the
/// speed / direction perturbation) and the canopy count.
SampledInputs sampleInputs(const UncertaintySpec& u, const SimulationCase& nominal, Rng& rng);

/// Read an uncertainty XML (the original's Uncertainty.xml format, plus the
/// extension elements named above). Missing scalar elements keep the paper
/// defaults; a missing wind model disables it. Throws simcore::InputError
/// (or std::runtime_error) "FILE:LINE: element <X>: message".
UncertaintySpec readUncertaintyFile(const std::string& path);
UncertaintySpec parseUncertaintyXml(const std::string& text, const std::string& fileName);
/// Read the extension elements <Inputs> (UncertaintySpec::inputs) and
/// <Correlation> under `parent` (the uncertainty XML's
/// StochasticCoefficients, or a design file's <Uncertainty>) into `u`, and
/// check them (UncertaintySpec::problem). Throws simcore::InputError naming
/// the file, line and element. Attributes of <Input>: name (default: the
/// target), target, apply = scale | offset (component targets; default
/// offset), distribution = normal | truncated_normal | uniform | lognormal
/// | triangular, and its parameters mean, sd, low, high, mode.
/// <Correlation inputs="a,b,...">r11,r12,...;r21,...;</Correlation> (or the
/// rows in a 'matrix' attribute).
void readUncertaintyExtensions(const tinyxml2::XMLElement* parent, const std::string& file, UncertaintySpec& u);

/// Write in the original's format (extension elements only when they differ
/// from the defaults of an original file); atomic.
void writeUncertaintyFile(const UncertaintySpec& u, const std::string& path);
std::string uncertaintyToXml(const UncertaintySpec& u);

} // namespace simcore
