// The Earth under a flight: WGS84 geometry and normal gravity from
// GeographicLib (Geocentric, LocalCartesian, NormalGravity).
#include "simcore/flight/earth.h"

#include <cmath>
#include <numbers>
#include <vector>

#include <GeographicLib/Geocentric.hpp>
#include <GeographicLib/LocalCartesian.hpp>
#include <GeographicLib/NormalGravity.hpp>

#include "simcore/flight/models.h"

namespace simcore {

EarthModel::EarthModel(double latitudeDeg, double longitudeDeg, double height, bool rotation)
    : mSiteAltitude(height), mGeodetic(true), mRotating(rotation), mLat(latitudeDeg), mLon(longitudeDeg)
{
    std::vector<double> m(9);
    const GeographicLib::Geocentric& earth = GeographicLib::Geocentric::WGS84();
    earth.Forward(latitudeDeg, longitudeDeg, height, mOrigin.x(), mOrigin.y(), mOrigin.z(), m);
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            mEnuToEcef(i, j) = m[static_cast<std::size_t>(3 * i + j)];
    // Omega along the Earth's axis: (0, cos(lat), sin(lat)) in the site's
    // east-north-up axes (geodetic latitude: the ellipsoid's normal).
    if (rotation) {
        const double phi = latitudeDeg * std::numbers::pi / 180.0;
        mOmega = kEarthRotationRate * Eigen::Vector3d(0.0, std::cos(phi), std::sin(phi));
    }
}

EarthModel EarthModel::forCase(const SimulationCase& sc)
{
    if (!sc.site.hasPosition)
        return EarthModel(sc.site.altitude);
    return EarthModel(sc.site.latitudeDeg, sc.site.longitudeDeg, sc.site.altitude, sc.settings.earthRotation);
}

Eigen::Vector3d EarthModel::gravity(const Eigen::Vector3d& r) const
{
    if (!mGeodetic)
        return Eigen::Vector3d(0.0, 0.0, -gravityAt(mSiteAltitude + r.z()));
    const Eigen::Vector3d x = mOrigin + mEnuToEcef * r;
    Eigen::Vector3d g;
    const GeographicLib::NormalGravity& ng = GeographicLib::NormalGravity::WGS84();
    if (mRotating)
        ng.U(x.x(), x.y(), x.z(), g.x(), g.y(), g.z());
    else
        ng.V0(x.x(), x.y(), x.z(), g.x(), g.y(), g.z());
    return mEnuToEcef.transpose() * g;
}

bool EarthModel::toGeodetic(const Eigen::Vector3d& r, double* lat, double* lon, double* h) const
{
    if (!mGeodetic)
        return false;
    const GeographicLib::LocalCartesian enu(mLat, mLon, mSiteAltitude, GeographicLib::Geocentric::WGS84());
    enu.Reverse(r.x(), r.y(), r.z(), *lat, *lon, *h);
    return true;
}

} // namespace simcore
