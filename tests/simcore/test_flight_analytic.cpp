// The flight core against closed-form solutions: vacuum ballistic flight
// under inverse-square gravity (radial Kepler motion in the altitude),
// energy conservation after burnout, rail exit speed from constant thrust,
// and the terminal descent speed under a canopy.
#include <QtTest>

#include <cmath>
#include <numbers>

#include "simcore/flight/flight.h"
#include "simcore/flight/models.h"

using namespace simcore;

namespace {

constexpr double kMu = kStandardGravity * kEarthRadius * kEarthRadius; // g0 R^2

/// A body of constant mass with thrust `thrust` from 0 to `burn` s (then a
/// 0.1 ms ramp to zero), drag coefficient `cd` (against Mach, constant) and
/// normal-force slope `cna`.
BodyTables makeBody(double mass, double thrust, double burn, double cd = 0.0, double cna = 0.0)
{
    BodyTables b;
    b.name = "Test";
    b.time = {0.0, burn, burn + 1e-4};
    b.thrust = {thrust, thrust, 0.0};
    b.mass = {mass, mass, mass};
    b.ixx = b.iyy = {1.0, 1.0, 1.0};
    b.izz = {0.01, 0.01, 0.01};
    b.cg = {0.5, 0.5, 0.5};
    b.cdMach = Table1D::constant(cd);
    b.cnAlpha = Table1D::constant(cna);
    b.cp = Table1D::constant(0.7);
    b.refArea = 0.01;
    b.refLength = 1.0;
    return b;
}

SimulationCase makeCase(const BodyTables& b, double rail, double declDeg, double azDeg)
{
    SimulationCase sc;
    Stage s;
    s.stack = b;
    sc.vehicle.stages = {s};
    sc.site.railLength = rail;
    sc.site.declinationDeg = declDeg;
    sc.site.azimuthDeg = azDeg;
    sc.settings.maxTime = 5000.0;
    return sc;
}

const FlightEvent* findEvent(const FlightResult& r, EventKind k, int body = 0)
{
    for (const FlightEvent& e : r.events)
        if (e.kind == k && e.body == body)
            return &e;
    return nullptr;
}

const TrajectorySample* sampleAt(const BodyResult& b, double t)
{
    for (const TrajectorySample& s : b.samples)
        if (s.time == t)
            return &s;
    return nullptr;
}

/// Time to go from radius r up to the apex of a radial Kepler orbit whose
/// apex is rMax, for mu: with a = rMax / 2, r = a (1 - cos eta), the time
/// from eta to pi is sqrt(a^3/mu) (delta + sin delta), delta = pi - eta.
double radialTime(double r, double rMax)
{
    const double a = 0.5 * rMax;
    const double u = (rMax - r) / a; // 1 + cos(eta) = 1 - cos(delta)
    const double delta = 2.0 * std::asin(std::sqrt(0.5 * u));
    return std::sqrt(a * a * a / kMu) * (delta + std::sin(delta));
}

/// Apex radius above radius r with vertical speed vz: mu/rMax = mu/r - vz^2/2.
double apexRadius(double r, double vz)
{
    const double k = r * vz * vz / (2.0 * kMu);
    return r / (1.0 - k);
}

double specificEnergy(const TrajectorySample& s)
{
    const double r = kEarthRadius + s.position.z();
    return 0.5 * s.velocity.squaredNorm() + kMu / kEarthRadius - kMu / r;
}

struct Ballistic {
    double tExit, apogee, tApogee, tLanding;
    Eigen::Vector3d landing;
};

/// The closed-form free flight from the rail-exit state.
Ballistic fromRailExit(double tExit, const Eigen::Vector3d& x, const Eigen::Vector3d& v)
{
    Ballistic b;
    b.tExit = tExit;
    const double r = kEarthRadius + x.z();
    const double rMax = apexRadius(r, v.z());
    b.apogee = rMax - kEarthRadius;
    b.tApogee = tExit + radialTime(r, rMax);
    b.tLanding = b.tApogee + radialTime(kEarthRadius, rMax);
    b.landing = Eigen::Vector3d(x.x() + v.x() * (b.tLanding - tExit), x.y() + v.y() * (b.tLanding - tExit), 0.0);
    return b;
}

} // namespace

class TestFlightAnalytic : public QObject {
    Q_OBJECT
private slots:
    void vacuumBallisticTilted()
    {
        // burnout on a 30 m rail (23.9 m travelled), so the free flight is
        // purely ballistic from the rail exit on
        SimulationCase sc = makeCase(makeBody(10.0, 2000.0, 0.5), 30.0, 30.0, 60.0);
        const FlightResult r = simulateFlight(sc);
        QCOMPARE(r.status, FlightStatus::Ok);
        const FlightEvent* ex = findEvent(r, EventKind::RailExit);
        QVERIFY(ex);
        QVERIFY(findEvent(r, EventKind::Burnout)->time < ex->time);
        const TrajectorySample* s = sampleAt(r.bodies[0], ex->time);
        QVERIFY(s);
        const Ballistic b = fromRailExit(ex->time, s->position, s->velocity);
        const BodyResult& br = r.bodies[0];
        qInfo("apogee %.9f (exact %.9f) at %.9f (%.9f); landing %.9f (%.9f) at (%.6f, %.6f) exact (%.6f, %.6f)",
            br.apogeeAltitude, b.apogee, br.apogeeTime, b.tApogee, br.landingTime, b.tLanding, br.landingPosition.x(),
            br.landingPosition.y(), b.landing.x(), b.landing.y());
        QVERIFY(std::abs(br.apogeeAltitude - b.apogee) < 1e-6 * b.apogee);
        QVERIFY(std::abs(br.apogeeTime - b.tApogee) < 1e-6);
        QVERIFY(std::abs(br.landingTime - b.tLanding) < 1e-6 * b.tLanding);
        const double range = std::hypot(b.landing.x(), b.landing.y());
        QVERIFY(range > 500.0);
        QVERIFY((br.landingPosition - b.landing).norm() < 1e-6 * range);
        QVERIFY(std::abs(br.landingPosition.z()) <= 1e-9);
        // the rail points 60 deg east of north: so does the range
        QVERIFY(std::abs(std::atan2(b.landing.x(), b.landing.y()) * 180.0 / std::numbers::pi - 60.0) < 1e-6);
    }
    void vacuumVerticalApogeeTime()
    {
        // vertical: the apogee time is the radial-Kepler time (v0/g to
        // first order), the flight returns to the pad
        SimulationCase sc = makeCase(makeBody(5.0, 1000.0, 0.2), 20.0, 0.0, 0.0);
        const FlightResult r = simulateFlight(sc);
        QCOMPARE(r.status, FlightStatus::Ok);
        const FlightEvent* ex = findEvent(r, EventKind::RailExit);
        const TrajectorySample* s = sampleAt(r.bodies[0], ex->time);
        const Ballistic b = fromRailExit(ex->time, s->position, s->velocity);
        const FlightEvent* ap = findEvent(r, EventKind::Apogee);
        QVERIFY(ap);
        qInfo("apogee event at %.10f s, exact %.10f s (v0/g estimate %.6f s)", ap->time, b.tApogee,
            ex->time + s->velocity.z() / gravityAt(s->position.z()));
        QVERIFY(std::abs(ap->time - b.tApogee) < 1e-6);
        QVERIFY(std::abs(ap->position.z() - b.apogee) < 1e-6 * b.apogee);
        QVERIFY(std::abs(r.summary.landingTime - b.tLanding) < 1e-6 * b.tLanding);
        QVERIFY(r.bodies[0].landingPosition.head<2>().norm() < 1e-9);
        QCOMPARE(r.bodies[0].landingPosition.z(), 0.0);
    }
    void energyConservedAfterBurnout()
    {
        // kinetic + potential energy (inverse-square potential, zero at the
        // pad) stays constant after burnout, at the accepted steps and on the
        // dense output between them
        for (double interval : {0.0, 0.05}) {
            SimulationCase sc = makeCase(makeBody(10.0, 2000.0, 0.5), 30.0, 20.0, 0.0);
            sc.settings.outputInterval = interval;
            const FlightResult r = simulateFlight(sc);
            QCOMPARE(r.status, FlightStatus::Ok);
            const double tb = findEvent(r, EventKind::Burnout)->time;
            double e0 = 0.0, worst = 0.0;
            int n = 0;
            for (const TrajectorySample& s : r.bodies[0].samples) {
                if (s.time < tb)
                    continue;
                const double e = specificEnergy(s);
                if (n++ == 0)
                    e0 = e;
                worst = std::max(worst, std::abs(e - e0));
            }
            qInfo("%s: energy %.6f J/kg over %d samples after burnout, worst relative drift %.3e",
                interval > 0.0 ? "dense output" : "steps", e0, n, worst / e0);
            QVERIFY(n > (interval > 0.0 ? 200 : 5));
            QVERIFY(worst < 1e-8 * e0);
        }
    }
    void railExitSpeedConstantThrust()
    {
        // constant thrust and mass, no drag: on the rail
        // v^2 = 2 (T/m) L - 2 g0 R L c / (R + L c), c = cos(declination)
        // (the exact work of inverse-square gravity); to first order
        // v = sqrt(2 (T/m - g cos(decl)) L)
        const double m = 4.0, T = 400.0, L = 6.0, decl = 10.0;
        SimulationCase sc = makeCase(makeBody(m, T, 5.0), L, decl, 90.0);
        const FlightResult r = simulateFlight(sc);
        QCOMPARE(r.status, FlightStatus::Ok);
        const double c = std::cos(decl * std::numbers::pi / 180.0);
        const double exact = std::sqrt(2.0 * (T / m) * L - 2.0 * kMu * L * c / (kEarthRadius * (kEarthRadius + L * c)));
        const double simple = std::sqrt(2.0 * (T / m - kStandardGravity * c) * L);
        qInfo("rail exit speed %.12f m/s, exact %.12f, first-order formula %.12f", r.summary.railExitSpeed, exact,
            simple);
        QVERIFY(std::abs(r.summary.railExitSpeed - exact) < 1e-9 * exact);
        QVERIFY(std::abs(r.summary.railExitSpeed - simple) < 1e-6 * simple);
        // time on the rail: L = a t^2 / 2 with a = T/m - g c (first order)
        const double tExit = std::sqrt(2.0 * L / (T / m - kStandardGravity * c));
        QVERIFY(std::abs(r.summary.railExitTime - tExit) < 1e-6 * tExit);
        // the exit point is L along the rail
        const FlightEvent* ex = findEvent(r, EventKind::RailExit);
        QVERIFY(std::abs(ex->position.norm() - L) < 1e-9);
        QVERIFY(std::abs(ex->position.z() - L * c) < 1e-9);
        QVERIFY(std::abs(ex->position.y()) < 1e-9); // azimuth 90: towards east
    }
    void massFlowFormsAtBurnout()
    {
        // vertical, drag-free, constant thrust T while the mass falls
        // linearly from m0 to m1 over tb. Velocity form (m dv/dt = T - m g):
        // the rocket equation v1 = (T tb / (m0 - m1)) ln(m0 / m1) - g tb.
        // Momentum form (d(m v)/dt = T - m g): m1 v1 = T tb - g tb (m0 + m1) / 2.
        // (g falls by ~2e-5 over the burn's 70-110 m; the closed forms take g0.)
        const double T = 400.0, m0 = 10.0, m1 = 6.0, tb = 2.0;
        BodyTables b = makeBody(m0, T, tb);
        b.mass = {m0, m1, m1};
        const double g = kStandardGravity;
        const double expected[2] = {
            (T * tb - g * tb * (m0 + m1) / 2.0) / m1, T * tb / (m0 - m1) * std::log(m0 / m1) - g * tb};
        for (int form = 0; form < 2; ++form) {
            SimulationCase sc = makeCase(b, 0.01, 0.0, 0.0);
            sc.settings.massFlow = form == 0 ? MassFlowForm::Momentum : MassFlowForm::Velocity;
            const FlightResult r = simulateFlight(sc);
            QCOMPARE(r.status, FlightStatus::Ok);
            const TrajectorySample* at = nullptr;
            for (const TrajectorySample& s : r.bodies[0].samples)
                if (!at || std::abs(s.time - tb) < std::abs(at->time - tb))
                    at = &s;
            QVERIFY(at && std::abs(at->time - tb) < 1e-9); // a table node ends a step
            const double v1 = at->velocity.z();
            qInfo("%s form: speed at burnout %.6f m/s, closed form %.6f m/s", form == 0 ? "momentum" : "velocity", v1,
                expected[form]);
            QVERIFY2(std::abs(v1 - expected[form]) < 1e-4 * expected[form], qPrintable(QString::number(v1)));
        }
        QVERIFY(expected[0] > expected[1] + 20.0); // the two forms are told apart
    }
    void padHoldUntilThrustExceedsWeight()
    {
        // thrust ramps from 0 to 200 N over 2 s: a 10 kg rocket waits on the
        // pad until T = m g (t0 = 0.98 s) and never slides below it
        BodyTables b = makeBody(10.0, 200.0, 3.0);
        b.time = {0.0, 2.0, 3.0, 3.0001};
        b.thrust = {0.0, 200.0, 200.0, 0.0};
        b.mass.assign(4, 10.0);
        b.ixx = b.iyy = {1.0, 1.0, 1.0, 1.0};
        b.izz = {0.01, 0.01, 0.01, 0.01};
        b.cg = {0.5, 0.5, 0.5, 0.5};
        SimulationCase sc = makeCase(b, 1.0, 0.0, 0.0);
        const FlightResult r = simulateFlight(sc);
        QCOMPARE(r.status, FlightStatus::Ok);
        const double t0 = 10.0 * kStandardGravity / 100.0;
        for (const TrajectorySample& s : r.bodies[0].samples) {
            QVERIFY(s.position.z() >= 0.0);
            if (s.time < t0)
                QCOMPARE(s.position.z(), 0.0);
        }
        // after lift-off: a = 10 t - g, so z = (10 / 6) (t - t0)^3 on the rail
        const double tExit = t0 + std::cbrt(6.0 / 10.0);
        qInfo("rail exit at %.9f s, expected %.9f s", r.summary.railExitTime, tExit);
        QVERIFY(std::abs(r.summary.railExitTime - tExit) < 1e-6);
    }
    void terminalDescentSpeed()
    {
        // constant-density table atmosphere, a drag-free body on a 2 m^2
        // canopy opened at apogee: it lands at sqrt(2 m g / (rho CdA))
        const double m = 5.0, rho = 1.0, cdA = 2.0;
        BodyTables b = makeBody(m, 600.0, 1.0);
        Parachute p;
        p.name = "Main";
        p.cdA = cdA;
        p.trigger = DeployTrigger::Apogee;
        b.parachutes = {p};
        SimulationCase sc = makeCase(b, 2.0, 5.0, 0.0);
        sc.atmosphere.kind = AtmosphereKind::Table;
        sc.atmosphere.altitude = {0.0, 10000.0};
        sc.atmosphere.density = {rho, rho};
        sc.atmosphere.temperature = {288.15, 288.15};
        const FlightResult r = simulateFlight(sc);
        QCOMPARE(r.status, FlightStatus::Ok);
        const double vt = std::sqrt(2.0 * m * kStandardGravity / (rho * cdA));
        const BodyResult& br = r.bodies[0];
        qInfo("landing speed %.10f m/s, terminal %.10f m/s, after %.1f s under canopy from %.1f m", br.landingSpeed, vt,
            br.landingTime - br.apogeeTime, br.apogeeAltitude);
        QVERIFY(br.apogeeAltitude > 100.0);
        QVERIFY(std::abs(br.landingSpeed - vt) < 1e-6 * vt);
        QVERIFY(findEvent(r, EventKind::Deployment));
        QCOMPARE(br.samples.back().phase, 2);
        QVERIFY(std::abs(br.samples.back().velocity.z() + vt) < 1e-6 * vt);
    }
};

QTEST_APPLESS_MAIN(TestFlightAnalytic)
#include "test_flight_analytic.moc"
