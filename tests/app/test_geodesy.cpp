// The KML export's site frame to WGS84 (app::localToGeodetic, GeographicLib
// LocalCartesian). On the equator a point d metres east on the site's
// horizontal plane is the Earth-centred point (a, d, 0), so its longitude is
// exactly atan(d / a); a flat approximation (d / a radians) is 7.4e-5 deg
// (8 m) off at 100 km, which the checks below resolve.
#include <QtTest>

#include <cmath>
#include <numbers>

#include "fileio.h"

class TestGeodesy : public QObject {
    Q_OBJECT
private slots:
    void eastOnTheEquatorIsExact()
    {
        constexpr double a = 6378137.0; // WGS84 equatorial radius
        constexpr double deg = 180.0 / std::numbers::pi;
        for (double d : {1000.0, 100000.0, -250000.0}) {
            double lat = 1.0, lon = 1.0;
            app::localToGeodetic(0.0, 0.0, d, 0.0, &lat, &lon);
            QVERIFY2(std::abs(lon - std::atan(d / a) * deg) < 1e-11, qPrintable(QString::number(d)));
            QVERIFY(std::abs(lat) < 1e-12);
        }
        double lat = 0, lon = 0;
        app::localToGeodetic(0.0, 0.0, 100000.0, 0.0, &lat, &lon);
        QVERIFY(std::abs(lon - 100000.0 / a * deg) > 7e-5); // not the flat approximation
    }

    void siteMapsToItselfAndLongitudeShifts()
    {
        double lat = 0, lon = 0;
        app::localToGeodetic(52.2053, 0.1218, 0.0, 0.0, &lat, &lon);
        QCOMPARE(lat, 52.2053);
        QVERIFY(std::abs(lon - 0.1218) < 1e-12);
        // the frame turns with the site's longitude: 1 km north of (52, 0)
        // and of (52, 10) differ by exactly 10 deg of longitude
        double lat0 = 0, lon0 = 0, lat10 = 0, lon10 = 0;
        app::localToGeodetic(52.0, 0.0, 300.0, 1000.0, &lat0, &lon0);
        app::localToGeodetic(52.0, 10.0, 300.0, 1000.0, &lat10, &lon10);
        QVERIFY(std::abs(lat10 - lat0) < 1e-12);
        QVERIFY(std::abs(lon10 - lon0 - 10.0) < 1e-12);
    }
};

QTEST_GUILESS_MAIN(TestGeodesy)
#include "test_geodesy.moc"
