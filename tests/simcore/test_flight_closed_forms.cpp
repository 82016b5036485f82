// The original's sample rocket (tests/data/crs/SimulationInput.xml) flown in
// conditions with a closed form:
// - in a uniform wind the canopy drifts with the air: from apogee to the
//   ground the rocket moves by wind x descent time;
// - after a wind step the stable rocket's pitch oscillates at the natural
//   frequency omega = sqrt(CNa q A (x_cp - x_cg) / I) of its restoring
//   moment (the aerodynamic damping of this rocket is a few per cent of
//   critical, which lowers the frequency by less than 0.1 %).
#include <QtTest>

#include <cmath>

#include "simcore/flight/flight.h"
#include "simcore/formats/crs_io.h"

using namespace simcore;

namespace {

SimulationCase sampleCase()
{
    return readSimulationInput(std::string(ROCKETSIM_TEST_DATA_DIR) + "/crs/SimulationInput.xml").sc;
}

/// A wind that blows FROM `fromEast`, `fromNorth` (the original's
/// convention) above `z1`, calm below `z0`, linear in between.
WindProfile windStep(double z0, double z1, double fromEast, double fromNorth)
{
    WindProfile w;
    w.name = "step";
    w.altitude = {0.0, z0, z1, 20000.0};
    w.east = {0.0, 0.0, fromEast, fromEast};
    w.north = {0.0, 0.0, fromNorth, fromNorth};
    w.up = {0.0, 0.0, 0.0, 0.0};
    return w;
}

double lerp(const std::vector<double>& x, const std::vector<double>& y, double q)
{
    if (q <= x.front())
        return y.front();
    for (std::size_t i = 1; i < x.size(); ++i)
        if (q <= x[i])
            return y[i - 1] + (q - x[i - 1]) / (x[i] - x[i - 1]) * (y[i] - y[i - 1]);
    return y.back();
}

} // namespace

class TestFlightClosedForms : public QObject {
    Q_OBJECT
private slots:
    void uniformWindDriftIsWindTimesDescentTime()
    {
        for (const auto& [fromEast, fromNorth] : {std::pair{-6.0, 0.0}, std::pair{3.0, -4.0}}) {
            SimulationCase sc = sampleCase();
            sc.wind = WindProfile{}; // uniform from the ground up
            sc.wind.name = "uniform";
            sc.wind.altitude = {0.0, 20000.0};
            sc.wind.east = {fromEast, fromEast};
            sc.wind.north = {fromNorth, fromNorth};
            sc.wind.up = {0.0, 0.0};
            const FlightResult r = simulateFlight(sc);
            QCOMPARE(r.status, FlightStatus::Ok);
            const BodyResult& b = r.bodies[0];
            const double descent = b.landingTime - b.apogeeTime;
            const Eigen::Vector2d moved = (b.landingPosition - b.apogeePosition).head<2>();
            const Eigen::Vector2d expected = -descent * Eigen::Vector2d(fromEast, fromNorth);
            qInfo("wind from (%.0f, %.0f) m/s, descent %.1f s: moved (%.2f, %.2f) m, wind x time (%.2f, %.2f) m",
                fromEast, fromNorth, descent, moved.x(), moved.y(), expected.x(), expected.y());
            // The canopy opens at apogee, where the rocket still moves with
            // its horizontal speed of the coast (it weathercocked into the
            // wind on the way up); it takes up the wind within seconds of a
            // 635 s descent: measured 5 m short of 3812 m (0.13 %); 0.5 %.
            QVERIFY2((moved - expected).norm() < 0.005 * expected.norm(),
                qPrintable(QString::number((moved - expected).norm())));
            QVERIFY(expected.norm() > 3000.0);
        }
    }

    void pitchOscillatesAtTheNaturalFrequency()
    {
        SimulationCase sc = sampleCase();
        BodyTables& t = sc.vehicle.stages[0].stack;
        // Mach-independent CNa and CP (two equal table entries; a single
        // entry would get the original's compressibility factor), so that
        // the restoring moment is exactly CNa alpha q A (x_cp - x_cg).
        const double cna = t.cnAlpha.y.front(), xcp = t.cp.y.front();
        t.cnAlpha = Table1D{{0.0, 5.0}, {cna, cna}};
        t.cp = Table1D{{0.0, 5.0}, {xcp, xcp}};
        // Calm up to 1000 m, then 10 m/s from the west by 1010 m: after
        // burnout (3.6 s, some 500 m), at constant mass and inertia.
        sc.wind = windStep(1000.0, 1010.0, -10.0, 0.0);
        sc.settings.outputInterval = 0.001;
        const FlightResult r = simulateFlight(sc);
        QCOMPARE(r.status, FlightStatus::Ok);
        const std::vector<TrajectorySample>& s = r.bodies[0].samples;
        // The pitch rate about the body's transverse axes: zero crossings
        // after the rocket has passed the step.
        std::size_t i0 = 0;
        while (i0 < s.size() && s[i0].position.z() < 1010.0)
            ++i0;
        QVERIFY(i0 < s.size());
        const int axis = std::abs(s[i0 + 50].omega.x()) > std::abs(s[i0 + 50].omega.y()) ? 0 : 1;
        std::vector<double> crossings;
        for (std::size_t i = i0 + 1; i < s.size() && crossings.size() < 5; ++i) {
            const double a = s[i - 1].omega[axis], b = s[i].omega[axis];
            if ((a < 0) != (b < 0))
                crossings.push_back(s[i - 1].time + a / (a - b) * (s[i].time - s[i - 1].time));
        }
        QCOMPARE(crossings.size(), std::size_t(5));
        const double period = (crossings[4] - crossings[0]) / 2; // four half-periods
        const double tMid = 0.5 * (crossings[0] + crossings[4]);
        std::size_t im = i0;
        while (s[im].time < tMid)
            ++im;
        const TrajectorySample& m = s[im];
        // Air-relative speed and the table atmosphere's density at that height.
        const Eigen::Vector3d air = m.velocity - Eigen::Vector3d(10.0, 0.0, 0.0);
        const double rho = lerp(sc.atmosphere.altitude, sc.atmosphere.density, m.position.z());
        const double q = 0.5 * rho * air.squaredNorm();
        const double cg = lerp(t.time, t.cg, m.time);
        const double inertia = lerp(t.time, axis == 0 ? t.ixx : t.iyy, m.time);
        const double omega = std::sqrt(cna * q * t.refArea * (xcp - cg) / inertia);
        const double expected = 2 * M_PI / omega;
        qInfo("at %.2f s, %.0f m, %.1f m/s: measured period %.4f s, sqrt(CNa q A (x_cp - x_cg) / I) gives %.4f s",
            m.time, m.position.z(), air.norm(), period, expected);
        // Over the two periods measured the speed falls by some 4 %, the
        // frequency with it by 2 %; taking q at their middle leaves < 1 %
        // (measured 0.3289 s against 0.3288 s).
        QVERIFY2(std::fabs(period / expected - 1.0) < 0.01, qPrintable(QString::number(period / expected)));
    }
};

QTEST_APPLESS_MAIN(TestFlightClosedForms)
#include "test_flight_closed_forms.moc"
