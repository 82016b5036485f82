// Serial staging: a two-stage vehicle built in code separates at burnout
// (or at a set time), the upper stage ignites after its delay, and both
// bodies fly to the ground with their own recovery.
#include <QtTest>

#include <cmath>

#include "simcore/flight/flight.h"

using namespace simcore;

namespace {

BodyTables makeBody(const std::string& name, double mass, double thrust, double burn, double cd)
{
    BodyTables b;
    b.name = name;
    if (thrust > 0.0) {
        b.time = {0.0, burn, burn + 0.01};
        b.thrust = {thrust, thrust, 0.0};
    } else {
        b.time = {0.0};
        b.thrust = {0.0};
    }
    const std::size_t n = b.time.size();
    b.mass.assign(n, mass);
    b.ixx.assign(n, 0.5 * mass);
    b.iyy.assign(n, 0.5 * mass);
    b.izz.assign(n, 0.01 * mass);
    b.cg.assign(n, 0.8);
    b.jetDamping.assign(n, 0.0);
    b.cdMach = Table1D({0.0, 0.8, 1.2}, {cd, cd * 1.3, cd * 1.6});
    b.cnAlpha = Table1D::constant(8.0);
    b.cp = Table1D::constant(1.2);
    b.refArea = 0.008;
    b.refLength = 2.0;
    return b;
}

Parachute chute(const std::string& name, double cdA, DeployTrigger trig, double alt = 0.0, double delay = 0.0)
{
    Parachute p;
    p.name = name;
    p.cdA = cdA;
    p.trigger = trig;
    p.altitude = alt;
    p.delay = delay;
    return p;
}

SimulationCase twoStage(bool namedSpent, bool spentTables)
{
    SimulationCase sc;
    Stage s0, s1;
    s0.stack = makeBody("Sustainer", 20.0, 3000.0, 1.0, 0.45);
    if (spentTables) {
        s0.spent = makeBody(namedSpent ? "Booster" : "", 8.0, 0.0, 0.0, 0.9);
        s0.spent.parachutes = {chute("Booster chute", 0.8, DeployTrigger::Apogee)};
    } else if (namedSpent) {
        s0.spent.name = "Booster";
    }
    s0.separationTime = -1.0; // at burnout
    s0.ignitionDelay = 1.0;
    s1.stack = makeBody("Sustainer", 12.0, 900.0, 2.0, 0.4);
    s1.stack.parachutes = {
        chute("Drogue", 0.3, DeployTrigger::Apogee), chute("Main", 3.0, DeployTrigger::Altitude, 300.0)};
    sc.vehicle.stages = {s0, s1};
    sc.site.railLength = 3.0;
    sc.site.declinationDeg = 4.0;
    sc.site.azimuthDeg = 45.0;
    sc.settings.maxTime = 3000.0;
    return sc;
}

std::vector<EventKind> kindsOf(const FlightResult& r, int body)
{
    std::vector<EventKind> k;
    for (const FlightEvent& e : r.events)
        if (e.body == body && e.kind != EventKind::ThrustCapped)
            k.push_back(e.kind);
    return k;
}

double eventTime(const FlightResult& r, EventKind k, int body, int nth = 0)
{
    for (const FlightEvent& e : r.events)
        if (e.kind == k && e.body == body && nth-- == 0)
            return e.time;
    return -1.0;
}

} // namespace

class TestFlightStaging : public QObject {
    Q_OBJECT
private slots:
    void separationAtBurnoutIgnitionDelay()
    {
        const SimulationCase sc = twoStage(true, true);
        const FlightResult r = simulateFlight(sc);
        QCOMPARE(r.status, FlightStatus::Ok);
        QCOMPARE(int(r.bodies.size()), 2);
        QCOMPARE(r.bodies[0].name, std::string("Sustainer"));
        QCOMPARE(r.bodies[1].name, std::string("Booster"));
        for (const BodyResult& b : r.bodies) {
            QVERIFY(b.landed);
            QVERIFY(std::abs(b.landingPosition.z()) <= 1e-9);
            QCOMPARE(b.samples.back().position.z(), b.landingPosition.z());
        }
        using K = EventKind;
        const std::vector<K> top = {K::Launch, K::RailExit, K::Burnout, K::Separation, K::Ignition, K::Burnout,
            K::Apogee, K::Deployment, K::Deployment, K::Landing};
        const std::vector<K> booster = {K::Separation, K::Apogee, K::Deployment, K::Landing};
        QVERIFY(kindsOf(r, 0) == top);
        QVERIFY(kindsOf(r, 1) == booster);
        // times
        const double burnout0 = eventTime(r, K::Burnout, 0);
        QVERIFY(std::abs(burnout0 - 1.01) < 1e-12);
        QCOMPARE(eventTime(r, K::Separation, 0), burnout0);
        QCOMPARE(eventTime(r, K::Separation, 1), burnout0);
        QVERIFY(std::abs(eventTime(r, K::Ignition, 0) - (burnout0 + 1.0)) < 1e-12);
        QVERIFY(std::abs(eventTime(r, K::Burnout, 0, 1) - (burnout0 + 1.0 + 2.01)) < 1e-12);
        // events are time-ordered overall
        for (std::size_t i = 1; i < r.events.size(); ++i)
            QVERIFY(r.events[i - 1].time <= r.events[i].time);
        // the upper stage flies higher and longer; the summary is its
        QVERIFY(r.bodies[0].apogeeAltitude > r.bodies[1].apogeeAltitude);
        QCOMPARE(r.summary.apogee, r.bodies[0].apogeeAltitude);
        QCOMPARE(r.summary.landingTime, r.bodies[0].landingTime);
        // the main opens descending through 300 m
        const double tMain = eventTime(r, K::Deployment, 0, 1);
        for (const FlightEvent& e : r.events)
            if (e.kind == K::Deployment && e.body == 0 && e.time == tMain)
                QVERIFY(std::abs(e.position.z() - 300.0) < 1e-6);

        // phases: body 0: 0 -> separation -> 1 -> apogee -> 2 -> drogue -> 3 -> main -> 4
        //         body 1: 0 -> separation -> 1 -> apogee -> 2 -> chute -> 3
        QCOMPARE(r.bodies[0].samples.front().phase, 0);
        QCOMPARE(r.bodies[0].samples.back().phase, 4);
        QCOMPARE(r.bodies[1].samples.back().phase, 3);
        for (const BodyResult& b : r.bodies)
            for (std::size_t i = 1; i < b.samples.size(); ++i) {
                QVERIFY(b.samples[i].phase >= b.samples[i - 1].phase);
                QVERIFY(b.samples[i].time >= b.samples[i - 1].time);
                QVERIFY(b.samples[i].distance >= b.samples[i - 1].distance);
            }
        // both tracks share the flight up to the separation
        const auto& s0 = r.bodies[0].samples;
        const auto& s1 = r.bodies[1].samples;
        std::size_t shared = 0;
        while (shared < s0.size() && shared < s1.size() && s0[shared].time < burnout0) {
            QCOMPARE(s0[shared].position, s1[shared].position);
            ++shared;
        }
        QVERIFY(shared > 5);
        // the upper stage coasts without thrust during the ignition delay, and
        // its mass is its own table's at time 0
        bool sawCoast = false, sawBurn = false;
        for (const TrajectorySample& s : s0) {
            if (s.time > burnout0 && s.time < burnout0 + 1.0) {
                sawCoast = true;
                QCOMPARE(s.thrust, 0.0);
                QCOMPARE(s.mass, 12.0);
            }
            if (s.time > burnout0 + 1.0 && s.time < burnout0 + 3.0)
                sawBurn = sawBurn || s.thrust > 0.0;
        }
        QVERIFY(sawCoast && sawBurn);
        // momentum split: the velocity is continuous across the separation
        for (const BodyResult& b : r.bodies) {
            const TrajectorySample* before = nullptr;
            const TrajectorySample* after = nullptr;
            for (const TrajectorySample& s : b.samples) {
                if (s.time == burnout0 && s.phase == 0)
                    before = &s;
                if (s.time == burnout0 && s.phase == 1)
                    after = &s;
            }
            QVERIFY(before && after);
            QVERIFY((before->velocity - after->velocity).norm() < 1e-9 * before->velocity.norm());
        }
    }
    void separationAtSetTime()
    {
        SimulationCase sc = twoStage(true, true);
        sc.vehicle.stages[0].separationTime = 1.5;
        sc.vehicle.stages[0].ignitionDelay = 0.0;
        const FlightResult r = simulateFlight(sc);
        QCOMPARE(r.status, FlightStatus::Ok);
        QCOMPARE(eventTime(r, EventKind::Separation, 0), 1.5);
        QCOMPARE(eventTime(r, EventKind::Ignition, 0), 1.5);
        QVERIFY(r.bodies[0].landed && r.bodies[1].landed);
    }
    void derivedSpentBodyAndDefaultNames()
    {
        // no spent tables: mass = stack mass at separation - next stack at 0
        SimulationCase sc = twoStage(false, false);
        const FlightResult r = simulateFlight(sc);
        QCOMPARE(r.status, FlightStatus::Ok);
        QCOMPARE(r.bodies[0].name, std::string("Sustainer"));
        QCOMPARE(r.bodies[1].name, std::string("Stage1"));
        QVERIFY(r.warnings.empty());
        const TrajectorySample& last = r.bodies[1].samples.back();
        QVERIFY(std::abs(last.mass - 8.0) < 1e-12);
        QVERIFY(r.bodies[1].landed);
        // without a canopy the spent stage falls faster than the upper stage's main
        QVERIFY(r.bodies[1].landingSpeed > r.bodies[0].landingSpeed);

        // unnamed stacks: Stage2 on top
        sc.vehicle.stages[1].stack.name.clear();
        QCOMPARE(simulateFlight(sc).bodies[0].name, std::string("Stage2"));

        // a next stack heavier than the whole: clamped, with a warning
        sc.vehicle.stages[1].stack.mass.assign(sc.vehicle.stages[1].stack.mass.size(), 25.0);
        sc.vehicle.stages[1].stack.ixx.assign(3, 10.0);
        const FlightResult w = simulateFlight(sc);
        QCOMPARE(w.status, FlightStatus::Ok);
        QVERIFY(!w.warnings.empty());
        QVERIFY(QString::fromStdString(w.warnings.front()).contains("clamped"));
    }
    void threeStages()
    {
        SimulationCase sc = twoStage(true, true);
        Stage mid = sc.vehicle.stages[0];
        mid.stack = makeBody("Mid", 12.0, 900.0, 2.0, 0.4);
        mid.spent = makeBody("MidSpent", 4.0, 0.0, 0.0, 0.9);
        mid.separationTime = -1.0;
        mid.ignitionDelay = 0.5;
        Stage top = sc.vehicle.stages[1];
        top.stack = makeBody("Top", 8.0, 400.0, 2.0, 0.35);
        top.stack.parachutes = {chute("Main", 1.5, DeployTrigger::ApogeeDelay, 0.0, 2.0)};
        sc.vehicle.stages = {sc.vehicle.stages[0], mid, top};
        const FlightResult r = simulateFlight(sc);
        QCOMPARE(r.status, FlightStatus::Ok);
        QCOMPARE(int(r.bodies.size()), 3);
        QCOMPARE(r.bodies[0].name, std::string("Top"));
        QCOMPARE(r.bodies[1].name, std::string("Booster"));
        QCOMPARE(r.bodies[2].name, std::string("MidSpent"));
        for (const BodyResult& b : r.bodies)
            QVERIFY(b.landed);
        // apogee + 2 s deployment of the top stage
        QVERIFY(std::abs(eventTime(r, EventKind::Deployment, 0) - (r.bodies[0].apogeeTime + 2.0)) < 1e-9);
        QCOMPARE(int(std::count_if(r.events.begin(), r.events.end(),
                     [](const FlightEvent& e) { return e.kind == EventKind::Ignition; })),
            2);
    }
};

QTEST_APPLESS_MAIN(TestFlightStaging)
#include "test_flight_staging.moc"
