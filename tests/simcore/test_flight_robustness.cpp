// What the flight core does with bad tables and hard flights: validation
// messages, the thrust-to-weight cap, flights that never land, non-finite
// physics, cancellation, a near-horizontal rail, canopy failures.
#include <QtTest>

#include <atomic>
#include <cmath>
#include <limits>
#include <numbers>

#include "simcore/flight/flight.h"

using namespace simcore;

namespace {

BodyTables makeBody(double mass = 5.0, double thrust = 300.0, double burn = 2.0)
{
    BodyTables b;
    b.name = "Test";
    b.time = {0.0, 0.05, burn, burn + 0.1};
    b.thrust = {0.0, thrust, thrust, 0.0};
    b.mass = {mass, mass, 0.9 * mass, 0.9 * mass};
    b.ixx = b.iyy = {0.5, 0.5, 0.45, 0.45};
    b.izz = {0.005, 0.005, 0.0045, 0.0045};
    b.cg = {0.6, 0.6, 0.58, 0.58};
    b.jetDamping = {0.0, 0.01, 0.01, 0.0};
    b.cdMach = Table1D({0.0, 0.5, 1.0}, {0.45, 0.5, 0.7});
    b.cnAlpha = Table1D::constant(9.0);
    b.cp = Table1D::constant(0.9);
    b.refArea = 0.005;
    b.refLength = 1.2;
    Parachute p;
    p.name = "Main";
    p.cdA = 1.0;
    p.trigger = DeployTrigger::Apogee;
    b.parachutes = {p};
    return b;
}

SimulationCase makeCase(const BodyTables& b)
{
    SimulationCase sc;
    Stage s;
    s.stack = b;
    sc.vehicle.stages = {s};
    sc.site.railLength = 2.0;
    sc.settings.maxTime = 3000.0;
    return sc;
}

bool anyContains(const std::vector<std::string>& v, const QString& a, const QString& b = {})
{
    for (const std::string& s : v) {
        const QString q = QString::fromStdString(s);
        if (q.contains(a) && (b.isEmpty() || q.contains(b)))
            return true;
    }
    return false;
}

int countEvents(const FlightResult& r, EventKind k)
{
    int n = 0;
    for (const FlightEvent& e : r.events)
        n += e.kind == k;
    return n;
}

} // namespace

class TestFlightRobustness : public QObject {
    Q_OBJECT
private slots:
    void validCaseHasNoProblems() { QVERIFY(validateCase(makeCase(makeBody())).empty()); }
    void nanInTable()
    {
        SimulationCase sc = makeCase(makeBody());
        sc.vehicle.stages[0].stack.mass[2] = std::numeric_limits<double>::quiet_NaN();
        const auto p = validateCase(sc);
        QVERIFY(anyContains(p, "mass[2]", "NaN"));
        QVERIFY(anyContains(p, "stage 1 stack 'Test'"));
        bool threw = false;
        try {
            simulateFlight(sc);
        } catch (const std::invalid_argument& e) {
            threw = true;
            QVERIFY(QString(e.what()).contains("mass[2] is NaN"));
        }
        QVERIFY(threw);

        SimulationCase c2 = makeCase(makeBody());
        c2.vehicle.stages[0].stack.cdMach.y[1] = std::numeric_limits<double>::quiet_NaN();
        QVERIFY(anyContains(validateCase(c2), "cdMach.y[1]", "NaN"));
        SimulationCase c3 = makeCase(makeBody());
        c3.wind.altitude = {0.0, 100.0};
        c3.wind.east = {1.0, std::numeric_limits<double>::infinity()};
        QVERIFY(anyContains(validateCase(c3), "wind profile", "east[1] is infinite"));
    }
    void tableProblemsNamed()
    {
        {
            SimulationCase sc = makeCase(makeBody());
            sc.vehicle.stages[0].stack.ixx.pop_back();
            QVERIFY(anyContains(validateCase(sc), "ixx has 3 values but time has 4"));
        }
        {
            SimulationCase sc = makeCase(makeBody());
            sc.vehicle.stages[0].stack.mass[1] = -2.0;
            QVERIFY(anyContains(validateCase(sc), "mass[1] = -2", "negative"));
        }
        {
            SimulationCase sc = makeCase(makeBody());
            sc.vehicle.stages[0].stack.time[2] = 0.05;
            QVERIFY(anyContains(validateCase(sc), "time is not strictly increasing"));
        }
        {
            SimulationCase sc = makeCase(makeBody());
            sc.vehicle.stages[0].stack.cg.clear();
            QVERIFY(anyContains(validateCase(sc), "cg is empty"));
            sc.vehicle.stages[0].stack.cp = Table1D();
            QVERIFY(anyContains(validateCase(sc), "cp is empty"));
        }
        {
            SimulationCase sc = makeCase(makeBody());
            sc.vehicle.stages[0].stack.cdMach = Table1D();
            QVERIFY(anyContains(validateCase(sc), "no drag table"));
            sc.vehicle.stages[0].stack.cdAlphaRe.x = {0.0, 0.1};
            sc.vehicle.stages[0].stack.cdAlphaRe.y = {1e5, 1e6, 1e7};
            sc.vehicle.stages[0].stack.cdAlphaRe.z = {0.5, 0.5, 0.5, 0.5};
            QVERIFY(anyContains(validateCase(sc), "cdAlphaRe has 4 values but its axes need 2 x 3"));
        }
        {
            SimulationCase sc = makeCase(makeBody());
            sc.vehicle.stages.clear();
            QVERIFY(anyContains(validateCase(sc), "no stage"));
        }
        {
            SimulationCase sc = makeCase(makeBody());
            sc.atmosphere.kind = AtmosphereKind::Table;
            sc.atmosphere.altitude = {0.0, 1000.0};
            sc.atmosphere.density = {1.2};
            sc.atmosphere.temperature = {288.0, 280.0};
            QVERIFY(anyContains(validateCase(sc), "atmosphere table", "density has 1 values"));
        }
        {
            SimulationCase sc = makeCase(makeBody());
            sc.site.declinationDeg = 95.0;
            QVERIFY(anyContains(validateCase(sc), "declinationDeg"));
            sc.site.declinationDeg = 0.0;
            sc.settings.relTol = 0.0;
            QVERIFY(anyContains(validateCase(sc), "relTol"));
        }
    }
    void thrustToWeightCapped()
    {
        // 5 kg, 14710 N: thrust-to-weight 300 > the cap of 250
        SimulationCase sc = makeCase(makeBody(5.0, 300.0 * 5.0 * 9.80665, 0.2));
        const FlightResult r = simulateFlight(sc);
        QCOMPARE(r.status, FlightStatus::Ok);
        QCOMPARE(countEvents(r, EventKind::ThrustCapped), 1);
        QVERIFY(anyContains(r.warnings, "capped at 250"));
        double maxRatio = 0.0;
        for (const TrajectorySample& s : r.bodies[0].samples)
            maxRatio = std::max(
                maxRatio, s.thrust / (s.mass * 9.80665 * std::pow(6371000.0 / (6371000.0 + s.position.z()), 2)));
        QVERIFY(maxRatio <= 250.0 * (1.0 + 1e-9));
        QVERIFY(maxRatio > 249.0);
        // a lower cap from the settings
        sc.settings.thrustToWeightCap = 100.0;
        const FlightResult r2 = simulateFlight(sc);
        QVERIFY(anyContains(r2.warnings, "capped at 100"));
        QVERIFY(r2.summary.apogee < r.summary.apogee);
    }
    void neverLandsWithinMaxTime()
    {
        // a huge canopy and a short time limit
        SimulationCase sc = makeCase(makeBody());
        sc.vehicle.stages[0].stack.parachutes[0].cdA = 500.0;
        sc.settings.maxTime = 60.0;
        const FlightResult r = simulateFlight(sc);
        QVERIFY2(r.steps + r.rejectedSteps < 200000, "stopped after a bounded amount of work");
        QCOMPARE(r.status, FlightStatus::Failed);
        QVERIFY(QString::fromStdString(r.failureReason).contains("no landing before the maximum time of 60 s"));
        QCOMPARE(countEvents(r, EventKind::Failure), 1);
        QVERIFY(!r.bodies[0].landed);
        QVERIFY(r.bodies[0].samples.back().time <= 60.0);
    }
    void doesNotLeaveTheRail()
    {
        // thrust below the weight: held on the pad, then a failure at burnout
        SimulationCase sc = makeCase(makeBody(5.0, 30.0, 2.0));
        const FlightResult r = simulateFlight(sc);
        QVERIFY2(r.steps + r.rejectedSteps < 200000, "stopped after a bounded amount of work");
        QCOMPARE(r.status, FlightStatus::Failed);
        QVERIFY(QString::fromStdString(r.failureReason).contains("did not leave the launch rail"));
        for (const TrajectorySample& s : r.bodies[0].samples)
            QCOMPARE(s.position.z(), 0.0);
    }
    void nonFinitePhysics()
    {
        // an absurd (finite) drag coefficient makes the forces overflow
        SimulationCase sc = makeCase(makeBody());
        sc.vehicle.stages[0].stack.cdMach = Table1D::constant(1e305);
        FlightResult r;
        try {
            r = simulateFlight(sc);
        } catch (...) {
            QFAIL("simulateFlight threw for a physical failure");
        }
        QVERIFY2(r.steps + r.rejectedSteps < 200000, "stopped after a bounded amount of work");
        QCOMPARE(r.status, FlightStatus::Failed);
        QVERIFY(!r.failureReason.empty());
        qInfo("reason: %s", r.failureReason.c_str());
    }
    void cancellation()
    {
        std::atomic<bool> cancel{true};
        FlightOptions o;
        o.cancel = &cancel;
        const FlightResult r = simulateFlight(makeCase(makeBody()), o);
        QCOMPARE(r.status, FlightStatus::Cancelled);
    }
    void nearlyHorizontalRailNoWind()
    {
        SimulationCase sc = makeCase(makeBody(5.0, 300.0, 2.0));
        sc.vehicle.stages[0].stack.parachutes.clear(); // a ballistic arc
        sc.site.declinationDeg = 89.0;
        sc.site.azimuthDeg = 200.0;
        const FlightResult r = simulateFlight(sc);
        QCOMPARE(r.status, FlightStatus::Ok);
        QVERIFY(r.bodies[0].landed);
        QVERIFY(std::abs(r.bodies[0].landingPosition.z()) <= 1e-9);
        QVERIFY(r.summary.railExitSpeed > 10.0);
        const Eigen::Vector3d l = r.bodies[0].landingPosition;
        qInfo("89 deg: rail exit %.2f m/s, apogee %.3f m, landing %.2f m away at %.2f s", r.summary.railExitSpeed,
            r.summary.apogee, l.head<2>().norm(), r.summary.landingTime);
        // it skims the ground: lands just beyond the end of the rail
        QVERIFY(l.head<2>().norm() > 2.0 * std::sin(89.0 * std::numbers::pi / 180.0));
        // towards azimuth 200 deg (south-south-west)
        const double az = std::atan2(l.x(), l.y()) * 180.0 / std::numbers::pi + 360.0;
        QVERIFY(std::abs(az - 200.0) < 1.0);
        for (const TrajectorySample& s : r.bodies[0].samples) {
            QVERIFY(s.position.allFinite() && s.velocity.allFinite());
            QVERIFY(s.position.z() >= -1e-9);
        }
        // exactly horizontal: leaves the rail on the ground
        sc.site.declinationDeg = 90.0;
        const FlightResult h = simulateFlight(sc);
        QCOMPARE(h.status, FlightStatus::Ok);
        QVERIFY(h.bodies[0].landed);
    }
    void unstableRocketInWindStillLands()
    {
        // CP ahead of the CG and a strong shear: tumbles, never throws, lands
        SimulationCase sc = makeCase(makeBody());
        sc.vehicle.stages[0].stack.cp = Table1D::constant(0.2);
        sc.vehicle.stages[0].stack.parachutes.clear();
        sc.wind.altitude = {0.0, 200.0, 1000.0};
        sc.wind.east = {5.0, 15.0, 25.0};
        sc.wind.north = {0.0, -5.0, 5.0};
        sc.wind.up = {0.0, 0.0, 0.0};
        const FlightResult r = simulateFlight(sc);
        QVERIFY2(r.steps + r.rejectedSteps < 200000, "stopped after a bounded amount of work");
        QCOMPARE(r.status, FlightStatus::Ok);
        QVERIFY(r.bodies[0].landed);
    }
    void canopyFailures()
    {
        BodyTables b = makeBody();
        Parachute drogue = b.parachutes[0];
        drogue.name = "Drogue";
        drogue.cdA = 0.2;
        Parachute main = drogue;
        main.name = "Main";
        main.cdA = 2.0;
        main.trigger = DeployTrigger::Altitude;
        main.altitude = 150.0;
        b.parachutes = {drogue, main};
        SimulationCase sc = makeCase(b);
        const FlightResult nominal = simulateFlight(sc);
        QCOMPARE(countEvents(nominal, EventKind::Deployment), 2);
        QCOMPARE(nominal.bodies[0].samples.back().phase, 3);

        // drogue fails: the main opens at 150 m and is the first canopy (firstChuteScale)
        FlightOptions o;
        o.dispersion.failedChuteMask = 1u;
        o.dispersion.firstChuteScale = 0.5;
        const FlightResult f = simulateFlight(sc, o);
        QCOMPARE(f.status, FlightStatus::Ok);
        QCOMPARE(countEvents(f, EventKind::Deployment), 1);
        const double vt = std::sqrt(2.0 * 4.5 * 9.80665 / (1.225 * (1.0 + 0.005 * 0.45 / 1.0)));
        QVERIFY(std::abs(f.summary.landingSpeed - vt) < 0.05 * vt); // main at half its CdA
        QVERIFY(f.summary.landingSpeed > nominal.summary.landingSpeed);

        // ballistic failure: nothing opens, 6-DOF to the ground
        sc.settings.ballisticFailure = true;
        const FlightResult bf = simulateFlight(sc);
        QCOMPARE(bf.status, FlightStatus::Ok);
        QCOMPARE(countEvents(bf, EventKind::Deployment), 0);
        QVERIFY(bf.summary.landingSpeed > 3.0 * nominal.summary.landingSpeed);
        QCOMPARE(bf.bodies[0].samples.back().phase, 1);

        // a never-trigger canopy never opens
        sc.settings.ballisticFailure = false;
        sc.vehicle.stages[0].stack.parachutes[0].trigger = DeployTrigger::Never;
        const FlightResult nv = simulateFlight(sc);
        QCOMPARE(countEvents(nv, EventKind::Deployment), 1);
    }
    void burnoutDelayCanopy()
    {
        // an ejection charge 4 s after burnout, before apogee
        BodyTables b = makeBody();
        b.parachutes[0].trigger = DeployTrigger::BurnoutDelay;
        b.parachutes[0].delay = 4.0;
        const FlightResult r = simulateFlight(makeCase(b));
        QCOMPARE(r.status, FlightStatus::Ok);
        double tb = -1, td = -1, ta = -1;
        for (const FlightEvent& e : r.events) {
            if (e.kind == EventKind::Burnout)
                tb = e.time;
            if (e.kind == EventKind::Deployment)
                td = e.time;
            if (e.kind == EventKind::Apogee)
                ta = e.time;
        }
        QVERIFY(std::abs(td - (tb + 4.0)) < 1e-12);
        QVERIFY(td < ta); // opens on the way up; the apogee still ends a phase
        QVERIFY(r.bodies[0].landed);
    }
};

QTEST_APPLESS_MAIN(TestFlightRobustness)
#include "test_flight_robustness.moc"
