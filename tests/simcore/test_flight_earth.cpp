// A full flight over the rotating Earth: the sample rocket flown straight
// up at 33 deg N without wind. The Coriolis acceleration of a vertical
// motion is -2 omega cos(lat) z' towards the east, so to first order the
// landing moves east by -2 omega cos(lat) times the integral of the altitude
// over the flight (the dropped body's (1/3) omega g t^3 cos(lat) is that
// integral for z = h - g t^2 / 2): westwards, since a flight spends its time
// above the ground. Without a position the flight is the original's.
#include <cmath>
#include <numbers>

#include <QtTest>

#include "simcore/flight/earth.h"
#include "simcore/flight/flight.h"
#include "simcore/formats/crs_io.h"

using namespace simcore;

namespace {

SimulationCase verticalCase()
{
    SimulationCase sc = readSimulationInput(ROCKETSIM_TEST_DATA_DIR "/crs/SimulationInput.xml").sc;
    sc.site.declinationDeg = 0.0;
    sc.wind = WindProfile{};
    sc.settings.outputInterval = 0.05; // dense samples for the integral of z
    return sc;
}

/// Integral of the altitude over the recorded samples (trapezoids), to
/// `until` seconds.
double altitudeIntegral(const BodyResult& b, double until = 1e300)
{
    double s = 0.0;
    for (std::size_t i = 1; i < b.samples.size() && b.samples[i].time <= until; ++i)
        s += 0.5 * (b.samples[i].position.z() + b.samples[i - 1].position.z()) *
            (b.samples[i].time - b.samples[i - 1].time);
    return s;
}

} // namespace

class TestFlightEarth : public QObject {
    Q_OBJECT

private slots:
    void landingShiftAt33North()
    {
        const double lat = 33.0;
        SimulationCase flat = verticalCase();
        const FlightResult a = simulateFlight(flat);
        QCOMPARE(a.status, FlightStatus::Ok);
        QVERIFY(std::abs(a.summary.landingEast) < 1e-6); // straight up and down
        QVERIFY(!a.summary.geodetic);

        SimulationCase still = flat;
        still.site.hasPosition = true;
        still.site.latitudeDeg = lat;
        still.site.longitudeDeg = -106.97;
        still.settings.earthRotation = false;
        const FlightResult b = simulateFlight(still);
        QCOMPARE(b.status, FlightStatus::Ok);
        QVERIFY(std::abs(b.summary.landingEast) < 0.05);

        SimulationCase turning = still;
        turning.settings.earthRotation = true;
        const FlightResult c = simulateFlight(turning);
        QCOMPARE(c.status, FlightStatus::Ok);
        // The canopy opens at apogee; under it the drag balances the
        // Coriolis force within seconds (drift ~ 2 omega cos(lat) v_t^2 / g,
        // 0.3 mm/s), so the shift is the ascent's: -2 omega cos(lat) times
        // the integral of z to apogee, less what the drag takes off the
        // horizontal speed on the way up.
        const double k = -2.0 * kEarthRotationRate * std::cos(lat * std::numbers::pi / 180.0);
        const double ascent = k * altitudeIntegral(c.bodies[0], c.summary.apogeeTime);
        qInfo("apogee %.1f m, landing at %.1f s; east shift %.3f m, first-order ascent %.3f m, north %.4f m",
            c.summary.apogee, c.summary.landingTime, c.summary.landingEast, ascent, c.summary.landingNorth);
        QVERIFY(ascent < -3.0 && ascent > -6.0); // a few metres west
        QVERIFY2(c.summary.landingEast < 0.8 * ascent && c.summary.landingEast > 1.0 * ascent,
            qPrintable(QString("%1 vs %2").arg(c.summary.landingEast).arg(ascent)));
        QVERIFY(std::abs(c.summary.landingNorth) < 0.1 * std::abs(ascent));
        // The landing point on WGS84.
        QVERIFY(c.summary.geodetic);
        double la = 0, lo = 0, h = 0;
        EarthModel(lat, -106.97, turning.site.altitude, true).toGeodetic(c.bodies[0].landingPosition, &la, &lo, &h);
        QCOMPARE(c.summary.landingLatDeg, la);
        QCOMPARE(c.summary.landingLonDeg, lo);
        QVERIFY(lo < -106.97); // west of the pad
        // Normal gravity at 33 deg (9.7962) is below the original's g0
        // (9.80665): the apogee is a little higher than the flat Earth's.
        QVERIFY(c.summary.apogee > a.summary.apogee);
        QVERIFY(c.summary.apogee < a.summary.apogee * 1.01);
    }

    void nearVacuumFlightAgainstFirstOrder()
    {
        // Aerodynamics scaled away and no canopy: the rocket coasts up and
        // falls back as in a vacuum, and the whole flight's first-order
        // shift -2 omega cos(lat) * integral of z dt holds.
        const double lat = 33.0;
        SimulationCase sc = verticalCase();
        sc.settings.ballisticFailure = true;
        sc.site.hasPosition = true;
        sc.site.latitudeDeg = lat;
        sc.site.longitudeDeg = -106.97;
        FlightOptions o;
        o.dispersion.cdScale = 1e-6;
        o.dispersion.cnScale = 1e-6;
        const FlightResult r = simulateFlight(sc, o);
        QCOMPARE(r.status, FlightStatus::Ok);
        const double expected =
            -2.0 * kEarthRotationRate * std::cos(lat * std::numbers::pi / 180.0) * altitudeIntegral(r.bodies[0]);
        qInfo("apogee %.0f m, landing at %.1f s: east %.2f m, first-order %.2f m", r.summary.apogee,
            r.summary.landingTime, r.summary.landingEast, expected);
        QVERIFY2(std::abs(r.summary.landingEast / expected - 1.0) < 0.01,
            qPrintable(QString("%1 vs %2").arg(r.summary.landingEast).arg(expected)));
    }
};

QTEST_GUILESS_MAIN(TestFlightEarth)
#include "test_flight_earth.moc"
