// Numerical robustness on the bundled sample rocket (tests/data/crs/
// SimulationInput.xml) pushed to extremes: flights that must fail (a
// singular state, a step size that must collapse, a rocket that never
// comes down) stop with a recorded reason within the step budget; extreme
// but valid flights (thrust-to-weight 250, 89 deg from vertical without
// wind, a 30 km apogee) fly to the ground without error. What
// test_flight_robustness already covers on a toy body (maxTime reached,
// overflowing drag, the 250 cap itself) is not repeated here.
#include <QtTest>

#include <algorithm>
#include <cmath>
#include <limits>

#include "simcore/formats/crs_io.h"
#include "simcore/flight/flight.h"
#include "simcore/flight/integrator.h"

using namespace simcore;

namespace {

constexpr double kG0 = 9.80665;

SimulationCase sampleCase()
{
    SimulationCase sc = readSimulationInput(ROCKETSIM_TEST_DATA_DIR "/crs/SimulationInput.xml").sc;
    sc.wind = WindProfile{};          // zero wind unless a test sets one
    sc.atmosphere = AtmosphereSpec{}; // US 1976: valid to 86 km (the sample's table stops lower)
    return sc;
}

BodyTables& stack(SimulationCase& sc) { return sc.vehicle.stages[0].stack; }

/// Largest thrust / weight over the thrust curve's nodes.
double peakThrustToWeight(const BodyTables& b)
{
    double r = 0.0;
    for (std::size_t i = 0; i < b.time.size(); ++i)
        r = std::max(r, b.thrust[i] / (b.mass[i] * kG0));
    return r;
}

void scaleThrust(BodyTables& b, double k)
{
    for (double& t : b.thrust)
        t *= k;
}

bool allSamplesFinite(const FlightResult& r)
{
    for (const BodyResult& b : r.bodies)
        for (const TrajectorySample& s : b.samples)
            if (!s.position.allFinite() || !s.velocity.allFinite())
                return false;
    return true;
}

int countEvents(const FlightResult& r, EventKind k)
{
    int n = 0;
    for (const FlightEvent& e : r.events)
        n += e.kind == k;
    return n;
}

/// A landed, finite, error-free flight.
void verifyCleanLanding(const FlightResult& r)
{
    QVERIFY2(r.failureReason.empty(), r.failureReason.c_str());
    QCOMPARE(int(r.status), int(FlightStatus::Ok));
    QVERIFY(!r.bodies.empty());
    QVERIFY(r.bodies[0].landed);
    QVERIFY(allSamplesFinite(r));
    QVERIFY(std::isfinite(r.summary.apogee) && std::isfinite(r.summary.landingTime));
    QCOMPARE(countEvents(r, EventKind::Failure), 0);
    QCOMPARE(countEvents(r, EventKind::Landing), 1);
}

} // namespace

class TestExtremeFlights : public QObject {
    Q_OBJECT
private slots:
    void sampleIsValid()
    {
        SimulationCase sc = sampleCase();
        QVERIFY(validateCase(sc).empty());
        const FlightResult r = simulateFlight(sc);
        verifyCleanLanding(r);
        qInfo("sample, no wind: apogee %.1f m, peak T/W %.1f", r.summary.apogee, peakThrustToWeight(stack(sc)));
    }

    void thrustToWeight250()
    {
        // The sample's motor scaled to a peak thrust-to-weight of 249.9,
        // just under the original's 250 ceiling: nothing is capped, the
        // rocket flies and lands.
        SimulationCase sc = sampleCase();
        const double tw = peakThrustToWeight(stack(sc));
        QVERIFY(tw > 1.0);
        scaleThrust(stack(sc), 249.9 / tw);
        QVERIFY(std::abs(peakThrustToWeight(stack(sc)) - 249.9) < 1e-9);
        QVERIFY(validateCase(sc).empty());
        sc.settings.maxTime = 20000.0; // the canopy descent from ~28 km is long
        const FlightResult r = simulateFlight(sc);
        verifyCleanLanding(r);
        QCOMPARE(countEvents(r, EventKind::ThrustCapped), 0);
        // ~250 g off the rail: the peak acceleration is about 249 g
        QVERIFY(r.summary.maxAcceleration > 200.0 * kG0);
        QVERIFY(r.summary.maxAcceleration < 260.0 * kG0);
        qInfo("T/W 249.9: apogee %.0f m, max speed %.0f m/s (Mach %.2f), max accel %.0f g, %ld steps", r.summary.apogee,
            r.summary.maxSpeed, r.summary.maxMach, r.summary.maxAcceleration / kG0, r.steps);
    }

    void declination89NoWind()
    {
        // The sample rail at 89 deg from vertical, no wind: a low skimming
        // flight that ends on the ground in the launch azimuth.
        SimulationCase sc = sampleCase();
        sc.site.declinationDeg = 89.0;
        sc.site.azimuthDeg = 45.0;
        QVERIFY(validateCase(sc).empty());
        const FlightResult r = simulateFlight(sc);
        verifyCleanLanding(r);
        for (const BodyResult& b : r.bodies)
            for (const TrajectorySample& s : b.samples)
                QVERIFY(s.position.z() >= -1e-6);
        const Eigen::Vector3d l = r.bodies[0].landingPosition;
        QVERIFY(l.head<2>().norm() > sc.site.railLength * std::sin(89.0 * M_PI / 180.0));
        const double az = std::atan2(l.x(), l.y()) * 180.0 / M_PI;
        QVERIFY2(std::abs(az - 45.0) < 2.0, qPrintable(QString::number(az)));
        qInfo(
            "89 deg: apogee %.2f m, landing %.1f m away at azimuth %.2f deg", r.summary.apogee, l.head<2>().norm(), az);
    }

    void apogee30km()
    {
        // The sample's motor at a thrust-to-weight of 150 and its drag
        // scaled (by bisection) until the apogee is 30-31 km: a flight at
        // Mach 5+ through the thin upper atmosphere and a long descent,
        // every trial landing cleanly.
        SimulationCase sc = sampleCase();
        sc.settings.maxTime = 20000.0; // a long canopy descent from 30 km
        BodyTables& b = stack(sc);
        scaleThrust(b, 150.0 / peakThrustToWeight(b));
        double lo = 0.3, hi = 1.0; // cdScale: lo climbs above 31 km, hi below 30 km
        FlightResult r;
        double cd = hi;
        for (int i = 0; i < 30; ++i) {
            cd = 0.5 * (lo + hi);
            FlightOptions o;
            o.dispersion.cdScale = cd;
            r = simulateFlight(sc, o);
            verifyCleanLanding(r);
            if (r.summary.apogee > 31000.0)
                lo = cd;
            else if (r.summary.apogee < 30000.0)
                hi = cd;
            else
                break;
        }
        QVERIFY2(
            r.summary.apogee >= 30000.0 && r.summary.apogee <= 31000.0, qPrintable(QString::number(r.summary.apogee)));
        QVERIFY(r.summary.maxMach > 3.0);
        QVERIFY(r.summary.landingTime > r.summary.apogeeTime);
        qInfo("30 km: drag x %.3f, apogee %.0f m at %.1f s, Mach %.2f, landed at %.0f s, %ld steps", cd,
            r.summary.apogee, r.summary.apogeeTime, r.summary.maxMach, r.summary.landingTime, r.steps);
    }

    void neverComesDown()
    {
        // A steady updraught stronger than the canopy's descent rate: the
        // rocket drifts upwards for ever. The flight stops at maxTime with
        // the reason recorded, the trajectory up to then kept.
        SimulationCase sc = sampleCase();
        sc.wind.altitude = {0.0, 100000.0};
        sc.wind.east = {0.0, 0.0};
        sc.wind.north = {0.0, 0.0};
        sc.wind.up = {-40.0, -40.0}; // FROM-vector: air moving upwards at 40 m/s
        sc.settings.maxTime = 400.0;
        QVERIFY(validateCase(sc).empty());
        const FlightResult r = simulateFlight(sc);
        QCOMPARE(int(r.status), int(FlightStatus::Failed));
        QVERIFY2(QString::fromStdString(r.failureReason).contains("no landing before the maximum time of 400 s"),
            r.failureReason.c_str());
        QCOMPARE(countEvents(r, EventKind::Failure), 1);
        QVERIFY(!r.bodies[0].landed);
        QVERIFY(allSamplesFinite(r));
        QVERIFY(r.bodies[0].samples.back().time <= 400.0);
        QVERIFY(r.bodies[0].samples.back().position.z() > r.summary.apogee * 0.5);
    }

    void singularMassStopsWithReason_data()
    {
        QTest::addColumn<double>("mass");
        QTest::addColumn<QString>("reason");
        // 1e200 m/s^2 overflows within a step; 1e30 m/s^2 stays finite but
        // needs steps far below the floor
        QTest::newRow("1e-200 kg") << 1e-200 << "non-finite state or forces at t = ";
        QTest::newRow("1e-30 kg") << 1e-30 << "step size collapse at t = ";
    }
    void singularMassStopsWithReason()
    {
        QFETCH(double, mass);
        QFETCH(QString, reason);
        // After burnout the mass table drops to a tiny positive mass (so it
        // passes validation): drag over that mass is ~1e200 (or 1e30) m/s^2,
        // the state must either overflow or need vanishing steps. Either way
        // the flight stops with a reason naming the time, within the step
        // budget, and nothing non-finite is recorded.
        SimulationCase sc = sampleCase();
        BodyTables& b = stack(sc);
        const double tb = b.time.back();
        b.time.push_back(tb + 0.5);
        b.thrust.push_back(0.0);
        b.mass.push_back(mass);
        for (std::vector<double>* v : {&b.ixx, &b.iyy, &b.izz, &b.ixy, &b.ixz, &b.iyz})
            if (!v->empty())
                v->push_back(v->back() * mass);
        b.cg.push_back(b.cg.back());
        if (!b.jetDamping.empty())
            b.jetDamping.push_back(0.0);
        const std::vector<std::string> problems = validateCase(sc);
        QVERIFY2(problems.empty(), problems.empty() ? "" : problems.front().c_str());
        FlightResult r;
        try {
            r = simulateFlight(sc);
        } catch (const std::exception& e) {
            QFAIL(qPrintable(QString("simulateFlight threw: ") + e.what()));
        }
        qInfo("status %d, reason '%s', %ld steps, %ld rejected", int(r.status), r.failureReason.c_str(), r.steps,
            r.rejectedSteps);
        QCOMPARE(int(r.status), int(FlightStatus::Failed));
        const QString why = QString::fromStdString(r.failureReason);
        QVERIFY2(why.contains(reason), r.failureReason.c_str());
        QVERIFY(why.contains("(SingleStage)"));
        QVERIFY(r.steps + r.rejectedSteps <= 5'000'001);
        QVERIFY(allSamplesFinite(r));
        QCOMPARE(countEvents(r, EventKind::Failure), 1);
    }

    void integratorStepCollapse()
    {
        // y' = y^2, y(0) = 1 blows up at t = 1: the integrator must report
        // a collapse (or a non-finite state) at the pole instead of looping,
        // in a bounded number of evaluations. (The numerical solution lags
        // the exact one by the tolerance, so it may stop a hair past t = 1,
        // with a huge but finite y.)
        DormandPrince dp(1);
        long evals = 0;
        auto f = [&](double, const double* y, double* dy) {
            ++evals;
            dy[0] = y[0] * y[0];
        };
        const double y0 = 1.0;
        dp.start(f, 0.0, &y0);
        StepStatus st = StepStatus::Accepted;
        int steps = 0;
        while (st == StepStatus::Accepted && steps < 1'000'000) {
            st = dp.step(f, 2.0);
            ++steps;
        }
        qInfo("blow-up: status %d at t = %.17g, y = %g after %d steps, %ld evaluations", int(st), dp.t(), dp.y()[0],
            steps, evals);
        QVERIFY(st != StepStatus::Accepted);
        QVERIFY2(std::abs(dp.t() - 1.0) < 1e-6, qPrintable(QString::number(dp.t(), 'g', 17)));
        QVERIFY(std::isfinite(dp.y()[0]) && dp.y()[0] > 1e6);
        QVERIFY(evals < 1'000'000);
        qInfo("blow-up: status %d at t = %.15g after %d steps, %ld evaluations", int(st), dp.t(), steps, evals);
    }

    void integratorNonFiniteDerivative()
    {
        // A derivative that is NaN from t = 0.5 on: NonFinite, not a hang.
        DormandPrince dp(1);
        auto f = [](double t, const double*, double* dy) {
            dy[0] = t < 0.5 ? 1.0 : std::numeric_limits<double>::quiet_NaN();
        };
        const double y0 = 0.0;
        dp.start(f, 0.0, &y0);
        StepStatus st = StepStatus::Accepted;
        int steps = 0;
        while (st == StepStatus::Accepted && steps < 100000) {
            st = dp.step(f, 1.0);
            ++steps;
        }
        QCOMPARE(int(st), int(StepStatus::NonFinite));
        QVERIFY(dp.t() <= 0.5);
        QVERIFY(std::isfinite(dp.y()[0]));
    }
};

QTEST_APPLESS_MAIN(TestExtremeFlights)
#include "test_extreme_flights.moc"
