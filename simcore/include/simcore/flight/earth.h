#pragma once
// The Earth under a flight. Without a geodetic site position (the original
// system's SimulationInput.xml) it is the original's: flat, not rotating,
// gravity g0 (R / (R + h))^2 straight down. With one, the site's local
// east-north-up frame on the WGS84 ellipsoid (GeographicLib): normal
// gravity by latitude and height, and, when the Earth rotates
// (FlightSettings::earthRotation), its centrifugal part and the Coriolis
// acceleration -2 Omega x v of the rotating frame. docs/physics.md.
#include <Eigen/Core>
#include <Eigen/Geometry>

#include "simcore/flight/vehicle.h"

namespace simcore {

constexpr double kEarthRotationRate = 7.292115e-5; ///< WGS84 omega, rad/s

class EarthModel {
public:
    /// The original's flat Earth at a site `siteAltitude` m above sea level.
    explicit EarthModel(double siteAltitude = 0.0) : mSiteAltitude(siteAltitude) {}
    /// The WGS84 Earth at a geodetic site (latitude, longitude in degrees,
    /// `height` m; mean sea level is taken for the ellipsoid, the geoid's
    /// undulation of < 110 m changes gravity by < 4e-5 relative).
    EarthModel(double latitudeDeg, double longitudeDeg, double height, bool rotation);
    /// The Earth a case flies over: geodetic when the site has a position.
    static EarthModel forCase(const SimulationCase& sc);

    bool geodetic() const { return mGeodetic; }
    bool rotating() const { return mRotating; }

    /// Acceleration of gravity at `r` (m, ENU from the site), ENU axes of the
    /// site: -gravityAt(h) e_up for the flat Earth; else the normal gravity
    /// (gravitation plus centrifugal) when rotating, the gravitation alone
    /// when not.
    Eigen::Vector3d gravity(const Eigen::Vector3d& r) const;
    /// Coriolis acceleration -2 Omega x v (v ground-relative, ENU); zero
    /// unless rotating.
    Eigen::Vector3d coriolis(const Eigen::Vector3d& v) const { return -2.0 * mOmega.cross(v); }
    /// Geodetic latitude, longitude (degrees) and height (m) of `r`
    /// (GeographicLib LocalCartesian); false for the flat Earth.
    bool toGeodetic(const Eigen::Vector3d& r, double* latitudeDeg, double* longitudeDeg, double* height) const;

private:
    double mSiteAltitude = 0.0;
    bool mGeodetic = false, mRotating = false;
    double mLat = 0.0, mLon = 0.0;
    Eigen::Vector3d mOrigin = Eigen::Vector3d::Zero(); ///< ECEF of the site, m
    Eigen::Matrix3d mEnuToEcef = Eigen::Matrix3d::Identity();
    Eigen::Vector3d mOmega = Eigen::Vector3d::Zero(); ///< Earth's rotation, site ENU axes
};

} // namespace simcore
