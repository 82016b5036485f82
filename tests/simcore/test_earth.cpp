// The Earth under a flight against closed forms: Somigliana's normal
// gravity, the free-air gradient, the eastward drift of a dropped body and
// the local frame's geodetic coordinates.
#include <cmath>
#include <numbers>

#include <QtTest>

#include "simcore/flight/earth.h"
#include "simcore/flight/models.h"

using namespace simcore;

namespace {

constexpr double kA = 6378137.0;         // WGS84 semi-major axis
constexpr double kE2 = 0.00669437999013; // first eccentricity squared
constexpr double kGammaE = 9.7803253359; // normal gravity at the equator
constexpr double kSomigliana = 0.00193185265241;

double rad(double deg) { return deg * std::numbers::pi / 180.0; }

/// Somigliana: normal gravity on the ellipsoid at geodetic latitude phi.
double somigliana(double latDeg)
{
    const double s2 = std::sin(rad(latDeg)) * std::sin(rad(latDeg));
    return kGammaE * (1.0 + kSomigliana * s2) / std::sqrt(1.0 - kE2 * s2);
}

} // namespace

class TestEarth : public QObject {
    Q_OBJECT

private slots:
    void flatEarthIsTheOriginals()
    {
        const EarthModel e(1401.0);
        QVERIFY(!e.geodetic() && !e.rotating());
        const Eigen::Vector3d g = e.gravity(Eigen::Vector3d(100.0, -50.0, 2500.0));
        QCOMPARE(g.z(), -gravityAt(3901.0));
        QCOMPARE(g.x(), 0.0);
        QCOMPARE(e.coriolis(Eigen::Vector3d(10.0, 20.0, 300.0)).norm(), 0.0);
        double lat = 0, lon = 0, h = 0;
        QVERIFY(!e.toGeodetic(Eigen::Vector3d::Zero(), &lat, &lon, &h));
    }

    void normalGravityByLatitude()
    {
        for (double lat : {0.0, 33.0, 52.2, 90.0}) {
            const EarthModel e(lat, 10.0, 0.0, true);
            const Eigen::Vector3d g = e.gravity(Eigen::Vector3d::Zero());
            QVERIFY2(std::abs(-g.z() - somigliana(lat)) < 1e-7, qPrintable(QString::number(-g.z() - somigliana(lat))));
            QVERIFY(std::hypot(g.x(), g.y()) < 1e-9); // along the ellipsoid's normal
        }
        // free-air gradient, about -3.086e-6 s^-2 at mid latitudes
        const EarthModel e(45.0, 0.0, 0.0, true);
        const double dg = e.gravity(Eigen::Vector3d(0, 0, 1000.0)).z() - e.gravity(Eigen::Vector3d::Zero()).z();
        QVERIFY2(std::abs(dg - 3.086e-3) < 1e-5, qPrintable(QString::number(dg)));
        // Without rotation: gravitation alone, larger by the centrifugal
        // omega^2 r cos(lat) projected on the normal.
        const EarthModel still(0.0, 0.0, 0.0, false);
        const double dc = -still.gravity(Eigen::Vector3d::Zero()).z() - somigliana(0.0);
        QVERIFY(std::abs(dc - kEarthRotationRate * kEarthRotationRate * kA) < 1e-6);
        QCOMPARE(still.coriolis(Eigen::Vector3d(0, 0, -100)).norm(), 0.0);
    }

    void droppedBodyDriftsEast()
    {
        // From rest 1000 m up at 33 deg N, r'' = g(r) - 2 Omega x v to the
        // ground (RK4, 1 ms): the first-order drift (1/3) omega g t^3 cos(lat).
        const double lat = 33.0;
        const EarthModel e(lat, -106.97, 0.0, true);
        Eigen::Vector3d r(0, 0, 1000.0), v = Eigen::Vector3d::Zero();
        auto acc = [&](const Eigen::Vector3d& p, const Eigen::Vector3d& u) -> Eigen::Vector3d {
            return e.gravity(p) + e.coriolis(u);
        };
        const double dt = 1e-3;
        double t = 0.0;
        while (true) {
            const Eigen::Vector3d k1v = acc(r, v), k1r = v;
            const Eigen::Vector3d k2v = acc(r + 0.5 * dt * k1r, v + 0.5 * dt * k1v), k2r = v + 0.5 * dt * k1v;
            const Eigen::Vector3d k3v = acc(r + 0.5 * dt * k2r, v + 0.5 * dt * k2v), k3r = v + 0.5 * dt * k2v;
            const Eigen::Vector3d k4v = acc(r + dt * k3r, v + dt * k3v), k4r = v + dt * k3v;
            const Eigen::Vector3d rn = r + dt / 6.0 * (k1r + 2 * k2r + 2 * k3r + k4r);
            const Eigen::Vector3d vn = v + dt / 6.0 * (k1v + 2 * k2v + 2 * k3v + k4v);
            if (rn.z() <= 0.0) {
                const double f = r.z() / (r.z() - rn.z());
                r += f * (rn - r);
                t += f * dt;
                break;
            }
            r = rn;
            v = vn;
            t += dt;
        }
        const double g = somigliana(lat);
        QVERIFY(std::abs(t - std::sqrt(2000.0 / g)) < 0.01);
        const double drift = kEarthRotationRate * g * t * t * t * std::cos(rad(lat)) / 3.0;
        QVERIFY2(std::abs(r.x() / drift - 1.0) < 0.01, qPrintable(QString("%1 vs %2 m").arg(r.x()).arg(drift)));
        QVERIFY(drift > 0.5 && drift < 0.7);
        QVERIFY(std::abs(r.y()) < 0.05 * drift);
    }

    void localFrameToGeodetic()
    {
        const double lat0 = 32.99, lon0 = -106.97;
        const EarthModel e(lat0, lon0, 1401.0, true);
        const double s2 = std::sin(rad(lat0)) * std::sin(rad(lat0));
        const double M = kA * (1 - kE2) / std::pow(1 - kE2 * s2, 1.5); // meridian radius
        const double N = kA / std::sqrt(1 - kE2 * s2);                 // prime vertical radius
        double lat = 0, lon = 0, h = 0;
        QVERIFY(e.toGeodetic(Eigen::Vector3d(0, 1000.0, 0), &lat, &lon, &h));
        QVERIFY(std::abs(lat - (lat0 + 1000.0 / (M + 1401.0) * 180.0 / std::numbers::pi)) < 1e-7);
        QVERIFY(std::abs(lon - lon0) < 1e-12);
        QVERIFY(e.toGeodetic(Eigen::Vector3d(1000.0, 0, 0), &lat, &lon, &h));
        QVERIFY(
            std::abs(lon - (lon0 + 1000.0 / ((N + 1401.0) * std::cos(rad(lat0))) * 180.0 / std::numbers::pi)) < 1e-7);
        QVERIFY(std::abs(h - 1401.0 - 1000.0 * 1000.0 / (2 * N)) < 1e-2); // the plane rises above the curved Earth
    }
};

QTEST_GUILESS_MAIN(TestEarth)
#include "test_earth.moc"
