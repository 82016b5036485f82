#pragma once
// One run's perturbations of the nominal flight (drawn by the Monte Carlo
// engine, applied by the physical models).
#include <vector>

namespace simcore {

/// Per-run multiplicative / additive perturbations applied by the models
/// (so a Monte Carlo run needs no copy of the tables). Defaults = nominal.
struct Dispersion {
    double cdScale = 1.0;             ///< multiplies every drag coefficient
    double cpScale = 1.0;             ///< multiplies the CP distance from the nose
    double cnScale = 1.0;             ///< multiplies CNa
    double firstChuteScale = 1.0;     ///< multiplies CdA of the first canopy to open
    double otherChuteScale = 1.0;     ///< multiplies CdA of the others
    double thrustScale = 1.0;         ///< multiplies the whole thrust curve
    double massScale = 1.0;           ///< multiplies mass and inertia
    double declinationDeltaDeg = 0.0; ///< added to the rail declination
    double azimuthDeltaDeg = 0.0;     ///< added to the rail azimuth
    /// Wind offset (FROM-vector, m/s) added to the wind profile, at altitudes
    /// `windOffsetAltitude` (empty = none). Interpolated, held above the top.
    std::vector<double> windOffsetAltitude, windOffsetEast, windOffsetNorth;
    /// Canopies that fail to open, by index in the body's parachute list
    /// (bit i set = canopy i of each body fails).
    unsigned failedChuteMask = 0;
};

} // namespace simcore
