// Static margin against time and Mach, and the design warnings (unstable,
// marginal, thrust-to-weight, rail exit speed).
#include <QtTest>

#include "designer/physics/aero.h"
#include "designer/formats/design_file.h"
#include "designer/physics/mass.h"
#include "designer/physics/vehicle_tables.h"

using namespace designer;

namespace {
std::string example(const char* n) { return std::string(ROCKETSIM_RESOURCES_DIR) + "/examples/" + n; }
bool has(const std::vector<DesignWarning>& w, const std::string& code)
{
    for (const DesignWarning& x : w)
        if (x.code == code)
            return true;
    return false;
}
} // namespace

class TestStability : public QObject {
    Q_OBJECT
private slots:
    void marginIsCpMinusCgInCalibres()
    {
        const Project d = loadProject(example("example.rsim"));
        const LiftoffSummary s = liftoffSummary(d.rocket);
        QVERIFY(std::fabs(s.margin - (s.cp - s.cg) / 0.11) < 1e-12);
        QVERIFY(s.margin > 1.0 && s.margin < 2.0);
    }

    void marginAgainstTimeGrowsAsPropellantBurns()
    {
        const Project d = loadProject(example("example.rsim"));
        const auto m = designer::marginAgainstTime(d.rocket, 0.3);
        QVERIFY(m.size() > 10);
        QVERIFY(std::fabs(m.front().second - liftoffSummary(d.rocket).margin) < 1e-9);
        QVERIFY(m.back().second > m.front().second); // aft motor mass leaves: CG forward
    }

    void marginAgainstMach()
    {
        const Project d = loadProject(example("example.rsim"));
        const auto m = designer::marginAgainstMach(d.rocket, {0.1, 0.5, 0.9, 2.0});
        QCOMPARE(m.size(), std::size_t(4));
        // Prandtl-Glauert raises the fins' share as Mach grows subsonically: CP moves aft.
        QVERIFY(m[2].second > m[0].second);
    }

    void warnings()
    {
        QVERIFY(has(stabilityWarnings(-0.5, 10), "unstable"));
        QVERIFY(has(stabilityWarnings(0.6, 10), "marginal"));
        QVERIFY(stabilityWarnings(1.5, 10).empty());
        QVERIFY(has(stabilityWarnings(1.5, 3.0), "low-thrust-to-weight"));
        QVERIFY(has(stabilityWarnings(1.5, 10, 12.0), "rail-exit-speed"));
        QVERIFY(!has(stabilityWarnings(1.5, 10, 20.0), "rail-exit-speed"));
        QVERIFY(!has(stabilityWarnings(1.5, 10, -1.0), "rail-exit-speed")); // unknown
    }

    void thrustToWeightAndRailExit()
    {
        const Project d = loadProject(example("example.rsim"));
        const LiftoffSummary s = liftoffSummary(d.rocket);
        // K570: 2062 N s over 3.59 s against 6.79 kg.
        QVERIFY(std::fabs(s.thrustToWeight - s.totalImpulse / s.burnTime / (s.mass * 9.80665)) < 1e-12);
        QVERIFY(std::fabs(s.totalImpulse - 2062.2) < 0.5);
        // Rail exit speed: at least the no-drag bound from the mean thrust is
        // not exceeded, and a longer rail gives a higher speed.
        const double v1 = railExitSpeed(d.rocket, 1.0), v3 = railExitSpeed(d.rocket, 3.0);
        QVERIFY(v1 > 10 && v1 < 25);
        QVERIFY(v3 > v1);
        // Kinematics with constant net acceleration bound the result:
        // v^2 <= 2 a_max L with a_max = Tmax / m - g.
        const double aMax = s.maxThrust / (s.mass - 1.033) - 9.80665;
        QVERIFY(v1 * v1 <= 2 * aMax * 1.0);
    }
};

QTEST_GUILESS_MAIN(TestStability)
#include "test_stability.moc"
