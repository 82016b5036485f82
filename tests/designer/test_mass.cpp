// Mass, centre of gravity and inertia tensors against closed forms: thick
// and thin tubes, a solid cone, a ring of fins, point masses, overrides and
// the motor burn.
#include <QtTest>

#include <cmath>

#include "designer/model/components.h"
#include "designer/physics/mass.h"
#include "designer/motors/motor.h"

using namespace designer;

namespace {
constexpr double kPi = 3.14159265358979323846;

Rocket singleTube(double ro, double ri, double len, double rho)
{
    Rocket r = makeEmptyRocket();
    Component t = makeComponent(ComponentKind::BodyTube);
    auto& b = std::get<BodyTube>(t.data);
    b.outerRadius = ro;
    b.thickness = ro - ri;
    b.length = len;
    t.material = {"test", MaterialType::Bulk, rho};
    r.stages[0].components.push_back(t);
    normaliseIds(r);
    return r;
}

bool near(double a, double b, double rel) { return std::fabs(a - b) <= rel * std::max(std::fabs(b), 1e-12); }
} // namespace

class TestMass : public QObject {
    Q_OBJECT
private slots:
    void thickTube()
    {
        const double ro = 0.05, ri = 0.04, L = 1.2, rho = 1850;
        const MassBreakdown mb = structureMass(singleTube(ro, ri, L, rho));
        const double m = rho * kPi * (ro * ro - ri * ri) * L;
        QVERIFY(near(mb.total.mass, m, 1e-12));
        QVERIFY(near(mb.total.cg, L / 2, 1e-12));
        // I_transverse = m (3 (ro^2 + ri^2) + L^2) / 12, I_roll = m (ro^2 + ri^2) / 2.
        QVERIFY(near(mb.total.inertia(0, 0), m * (3 * (ro * ro + ri * ri) + L * L) / 12, 1e-12));
        QVERIFY(near(mb.total.inertia(1, 1), m * (3 * (ro * ro + ri * ri) + L * L) / 12, 1e-12));
        QVERIFY(near(mb.total.inertia(2, 2), m * (ro * ro + ri * ri) / 2, 1e-12));
        QCOMPARE_LE(
            std::fabs(mb.total.inertia(0, 1)) + std::fabs(mb.total.inertia(0, 2)) + std::fabs(mb.total.inertia(1, 2)),
            1e-15);
    }

    void thinTube()
    {
        // Thin wall limit: I_roll -> m r^2, I_transverse -> m (6 r^2 + L^2) / 12.
        const double ro = 0.05, ri = 0.04999, L = 0.5;
        const MassBreakdown mb = structureMass(singleTube(ro, ri, L, 1000));
        const double m = mb.total.mass, r = 0.049995;
        QVERIFY(near(mb.total.inertia(2, 2), m * r * r, 1e-6));
        QVERIFY(near(mb.total.inertia(0, 0), m * (6 * r * r + L * L) / 12, 1e-6));
    }

    void solidCone()
    {
        Rocket r = makeEmptyRocket();
        Component n = makeComponent(ComponentKind::NoseCone);
        auto& nc = std::get<NoseCone>(n.data);
        nc.shape = NoseShape::Conical;
        nc.length = 0.3;
        nc.baseRadius = 0.05;
        nc.filled = true;
        n.material = {"test", MaterialType::Bulk, 1000};
        r.stages[0].components.push_back(n);
        const MassBreakdown mb = structureMass(r);
        const double R = 0.05, L = 0.3, m = 1000 * kPi * R * R * L / 3;
        // Solid cone: CG 3L/4 from the tip, I_roll = 3/10 m R^2,
        // I_transverse about the CG = m (3 R^2 / 20 + 3 L^2 / 80).
        QVERIFY2(near(mb.total.mass, m, 1e-5), qPrintable(QString::number(mb.total.mass / m - 1)));
        QVERIFY(near(mb.total.cg, 0.75 * L, 1e-5));
        QVERIFY(near(mb.total.inertia(2, 2), 0.3 * m * R * R, 1e-4));
        QVERIFY(near(mb.total.inertia(0, 0), m * (3 * R * R / 20 + 3 * L * L / 80), 1e-4));
    }

    void finRing()
    {
        // Four rectangular fins (span s, chord c, thickness t) on a tube of radius R.
        Rocket r = singleTube(0.02, 0.019, 0.3, 0.0); // massless tube
        Component f = makeComponent(ComponentKind::TrapezoidalFinSet);
        auto& fs = std::get<TrapezoidalFinSet>(f.data);
        const double s = 0.04, c = 0.06, t = 0.003, R = 0.02, rho = 700;
        fs.fins.count = 4;
        fs.fins.thickness = t;
        fs.rootChord = c;
        fs.tipChord = c;
        fs.span = s;
        fs.sweepLength = 0;
        f.material = {"test", MaterialType::Bulk, rho};
        f.placement = {AxialMethod::Bottom, 0};
        r.stages[0].components[0].children.push_back(f);
        const MassBreakdown mb = structureMass(r);
        const double m = rho * s * c * t;
        QVERIFY(near(mb.total.mass, 4 * m, 1e-12));
        QVERIFY(near(mb.total.cg, 0.3 - c / 2, 1e-9));
        // Roll: 4 [m (s^2 + t^2)/12 + m (R + s/2)^2].
        QVERIFY(near(mb.total.inertia(2, 2), 4 * (m * (s * s + t * t) / 12 + m * std::pow(R + s / 2, 2)), 1e-4));
        // Transverse (x): two fins in the x-z plane, two in the y-z plane.
        const double inPlane = m * (s * s + c * c) / 12 + m * std::pow(R + s / 2, 2); // fins on the y axis about x
        const double edgeOn = m * (c * c + t * t) / 12;                               // fins on the x axis about x
        QVERIFY2(near(mb.total.inertia(0, 0), 2 * inPlane + 2 * edgeOn, 1e-4),
            qPrintable(QString("%1 vs %2").arg(mb.total.inertia(0, 0)).arg(2 * inPlane + 2 * edgeOn)));
        QVERIFY(near(mb.total.inertia(0, 0), mb.total.inertia(1, 1), 1e-9));
    }

    void pointMassAndOverrides()
    {
        Rocket r = singleTube(0.05, 0.048, 1.0, 1000);
        const double tubeMass = structureMass(r).total.mass;
        Component pm = makeComponent(ComponentKind::MassComponent);
        std::get<MassComponent>(pm.data).mass = 0.5;
        std::get<MassComponent>(pm.data).length = 0.0;
        pm.placement = {AxialMethod::Top, 0.1};
        r.stages[0].components[0].children.push_back(pm);
        MassBreakdown mb = structureMass(r);
        QVERIFY(near(mb.total.mass, tubeMass + 0.5, 1e-12));
        QVERIFY(near(mb.total.cg, (tubeMass * 0.5 + 0.5 * 0.1) / (tubeMass + 0.5), 1e-12));
        // Override the tube's own mass and CG.
        Component& tube = r.stages[0].components[0];
        tube.massOverride.overrideMass = true;
        tube.massOverride.mass = 2.0;
        tube.massOverride.overrideCg = true;
        tube.massOverride.cg = 0.6;
        mb = structureMass(r);
        QVERIFY(near(mb.total.mass, 2.5, 1e-12));
        QVERIFY(near(mb.total.cg, (2.0 * 0.6 + 0.5 * 0.1) / 2.5, 1e-12));
        // Override covering the children: the subtree weighs 3 kg.
        tube.massOverride.includesChildren = true;
        tube.massOverride.mass = 3.0;
        mb = structureMass(r);
        QVERIFY(near(mb.total.mass, 3.0, 1e-12));
        QCOMPARE(mb.components.size(), std::size_t(1));
    }

    void motorBurn()
    {
        Rocket r = singleTube(0.02, 0.019, 0.5, 1000);
        auto& mount = std::get<BodyTube>(r.stages[0].components[0].data).mount;
        mount.isMotorMount = true;
        mount.overhang = 0.01;
        simcore::MotorCurve& m = mount.motor.curve;
        m.name = "T100";
        m.length = 0.1;
        m.diameter = 0.029;
        m.loadedMass = 0.2;
        m.dryMass = 0.1;
        m.time = {0.0, 0.1, 1.0, 1.1};
        m.thrust = {0.0, 100.0, 100.0, 0.0};
        const auto motors = placedMotors(r);
        QCOMPARE(motors.size(), std::size_t(1));
        QVERIFY(near(motors[0].top, 0.5 + 0.01 - 0.1, 1e-12));
        QVERIFY(near(motorMass(motors, 0.0).mass, 0.2, 1e-12));
        // Impulse 5 + 90 + 5 = 100 N s; at t = 0.6, 5 + 50 = 55 % delivered.
        QVERIFY(near(motorMass(motors, 0.6).mass, 0.2 - 0.55 * 0.1, 1e-9));
        QVERIFY(near(motorMassBurnt(motors).mass, 0.1, 1e-12));
        QVERIFY(near(motorMass(motors, 0.0).cg, 0.41 + 0.05, 1e-9));
    }
};

QTEST_GUILESS_MAIN(TestMass)
#include "test_mass.moc"
