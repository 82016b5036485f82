// Safety probabilities: point-in-polygon, the Wilson interval against
// published values, landing inside zones and outside the recovery area.
#include <QtTest>

#include <cmath>

#include "simcore/statistics/statistics.h"

using namespace simcore;

namespace {
Polygon2D square(double x0, double y0, double x1, double y1)
{
    Polygon2D p;
    p.vertices = {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
    return p;
}
} // namespace

class TestSafety : public QObject {
    Q_OBJECT
private slots:
    void polygon()
    {
        const Polygon2D s = square(0, 0, 10, 10);
        QVERIFY(s.contains({5, 5}));
        QVERIFY(!s.contains({11, 5}));
        QCOMPARE(s.area(), 100.0);
        Polygon2D l; // an L shape (concave)
        l.vertices = {{0, 0}, {10, 0}, {10, 2}, {2, 2}, {2, 10}, {0, 10}};
        QVERIFY(l.contains({1, 8}));
        QVERIFY(!l.contains({5, 5}));
        QCOMPARE(l.area(), 36.0);
    }

    void wilsonIntervalKnownValues()
    {
        // 5 of 10 at 95 %: (0.2366, 0.7634); 0 of 20: (0, 0.1611); 81 of 263: (0.2553, 0.3662).
        ProbabilityEstimate e = wilsonInterval(5, 10);
        QVERIFY(std::fabs(e.low - 0.2366) < 5e-4 && std::fabs(e.high - 0.7634) < 5e-4);
        e = wilsonInterval(0, 20);
        QCOMPARE(e.low, 0.0);
        QVERIFY(std::fabs(e.high - 0.1611) < 5e-4);
        e = wilsonInterval(81, 263);
        QVERIFY(std::fabs(e.p - 81.0 / 263.0) < 1e-12);
        QVERIFY(std::fabs(e.low - 0.2553) < 5e-4 && std::fabs(e.high - 0.3662) < 5e-4);
        e = wilsonInterval(5, 10, 0.99);
        QVERIFY(e.low < 0.2366 && e.high > 0.7634);
        e = wilsonInterval(0, 0);
        QCOMPARE(e.high, 1.0);
    }

    void landingZones()
    {
        std::vector<Eigen::Vector2d> land;
        for (int i = 0; i < 100; ++i)
            land.emplace_back(i, 0.5); // x = 0..99
        const std::vector<Polygon2D> zones{square(-0.5, 0, 9.5, 1), square(89.5, 0, 200, 1)};
        const Polygon2D recovery = square(-1, -1, 79.5, 2);
        const SafetyReport r = safetyReport(land, zones, &recovery);
        QCOMPARE(r.insideZone.size(), std::size_t(2));
        QCOMPARE(r.insideZone[0].hits, 10L);
        QCOMPARE(r.insideZone[1].hits, 10L);
        QCOMPARE(r.insideAnyZone.hits, 20L);
        QCOMPARE(r.outsideRecovery.hits, 20L); // x = 80..99
        QCOMPARE(r.outsideRecovery.total, 100L);
        QVERIFY(r.insideAnyZone.low < 0.2 && r.insideAnyZone.high > 0.2);
        const SafetyReport none = safetyReport(land, {}, nullptr);
        QCOMPARE(none.outsideRecovery.total, 0L);
    }
};

QTEST_GUILESS_MAIN(TestSafety)
#include "test_safety.moc"
