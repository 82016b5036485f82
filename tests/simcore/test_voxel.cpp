// Voxel grids of sigma tubes and the Table 5 comparison, against the exact
// volumes of straight tubes offset by a known amount.
#include <QtTest>

#include <cmath>

#include "simcore/statistics/voxel.h"

using namespace simcore;

namespace {

/// A straight 1-sigma tube of radius r along +x from 0 to len at (y0, z0).
TrajectoryStatistics straightTube(double r, double len, double y0, double z0, int points = 21)
{
    TrajectoryStatistics st;
    st.points = points;
    for (int j = 0; j < points; ++j) {
        st.mean.emplace_back(len * j / (points - 1), y0, z0);
        st.covariance.push_back(Eigen::Matrix3d::Identity() * r * r);
    }
    return st;
}

double tubeVolume(double r, double len) { return M_PI * r * r * len + 4.0 / 3.0 * M_PI * r * r * r; }

/// Volume shared by two such tubes whose axes are d apart: the lens of two
/// circles times the length, plus the lens of the two spherical caps.
double sharedVolume(double r, double len, double d)
{
    const double lens = 2 * r * r * std::acos(d / (2 * r)) - 0.5 * d * std::sqrt(4 * r * r - d * d);
    const double sphereLens = M_PI * (4 * r + d) * (2 * r - d) * (2 * r - d) / 12.0;
    return lens * len + sphereLens;
}

} // namespace

class TestVoxel : public QObject {
    Q_OBJECT
private slots:
    void packUnpack()
    {
        for (int i : {-1000000, -1, 0, 7, 999999}) {
            int a, b, c;
            VoxelSet::unpack(VoxelSet::pack(i, -i, i / 2), a, b, c);
            QCOMPARE(a, i);
            QCOMPARE(b, -i);
            QCOMPARE(c, i / 2);
        }
        QVERIFY_THROWS_EXCEPTION(std::out_of_range, VoxelSet::pack(2000000, 0, 0));
        const VoxelSet v =
            VoxelSet::fromKeys(20.0, {VoxelSet::pack(1, 2, 3), VoxelSet::pack(-1, 0, 0), VoxelSet::pack(1, 2, 3)});
        QCOMPARE(v.size(), std::size_t(2));
        QVERIFY(v.contains(-1, 0, 0));
        QVERIFY(!v.contains(0, 0, 0));
        QVERIFY((v.centre(VoxelSet::pack(-1, 0, 0)) - Eigen::Vector3d(-10, 10, 10)).norm() < 1e-12);
    }

    void countsOfHandSets()
    {
        const VoxelSet a = VoxelSet::fromKeys(
            1.0, {VoxelSet::pack(0, 0, 0), VoxelSet::pack(1, 0, 0), VoxelSet::pack(2, 0, 0), VoxelSet::pack(3, 0, 0)});
        const VoxelSet b =
            VoxelSet::fromKeys(1.0, {VoxelSet::pack(2, 0, 0), VoxelSet::pack(3, 0, 0), VoxelSet::pack(4, 0, 0)});
        const VoxelComparison c = compareVoxels(a, b);
        QCOMPARE(c.unchanged, 2L);
        QCOMPARE(c.removed, 2L);
        QCOMPARE(c.added, 1L);
        QCOMPARE(c.unchangedPct, 50.0);
        QCOMPARE(c.removedPct, 50.0);
        QCOMPARE(c.addedPct, 25.0);
    }

    void voxelVolumeOfATube()
    {
        const TrajectoryStatistics st = straightTube(50, 1000, 3, 500);
        const SigmaTube t(st, 1.0);
        const VoxelSet v = voxelizeTube(t, 10.0);
        const double exact = tubeVolume(50, 1000);
        QVERIFY2(
            std::fabs(v.volume() / exact - 1.0) < 0.02, qPrintable(QString("%1 vs %2").arg(v.volume()).arg(exact)));
        // k = 2 doubles the radius.
        const VoxelSet v2 = voxelizeTube(SigmaTube(st, 2.0), 10.0);
        QVERIFY(std::fabs(v2.volume() / tubeVolume(100, 1000) - 1.0) < 0.02);
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, voxelizeTube(t, 0.0));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, voxelizeTube(t, 0.001));
    }

    void offsetTubesCompareLikeTheirExactVolumes()
    {
        const double r = 50, len = 1000, d = 50;
        const TrajectoryStatistics a = straightTube(r, len, 0, 500);
        const TrajectoryStatistics b = straightTube(r, len, d, 500);
        const double unchanged = 100.0 * sharedVolume(r, len, d) / tubeVolume(r, len); // 38.6 %
        const auto rows = compareScenarios(a, b, 1.0, {20, 10, 5});
        QCOMPARE(rows.size(), std::size_t(3));
        for (const VoxelComparison& c : rows) {
            QVERIFY(std::fabs(c.removedPct + c.unchangedPct - 100.0) < 1e-9);
            const double tol = c.block >= 20 ? 3.0 : 1.5; // percentage points
            QVERIFY2(std::fabs(c.unchangedPct - unchanged) < tol,
                qPrintable(QString("block %1: %2 vs %3").arg(c.block).arg(c.unchangedPct).arg(unchanged)));
            // At 20 m (0.4 radius) the two tubes sit differently on the grid,
            // so their cell counts differ by ~7 %: check the added share finer.
            if (c.block <= 10)
                QVERIFY(std::fabs(c.addedPct - (100.0 - unchanged)) < tol);
        }
        // Identical scenarios: nothing added or removed.
        const auto same = compareScenarios(a, a, 1.0, {20});
        QCOMPARE(same[0].unchangedPct, 100.0);
        QCOMPARE(same[0].added, 0L);
        // Disjoint tubes: everything removed and added.
        const auto far = compareScenarios(a, straightTube(r, len, 500, 500), 1.0, {20});
        QCOMPARE(far[0].unchanged, 0L);
        QCOMPARE(far[0].removedPct, 100.0);
    }

    void exactHullMatchesSweptForEqualShapes()
    {
        // Equal-shape neighbours: the swept set is the hull, so both
        // memberships give the same cells (axes off the grid's symmetry, so
        // that no cell centre lies exactly on a tube's surface).
        const auto swept =
            compareScenarios(straightTube(50, 1000, 3.3, 501.7), straightTube(50, 1000, 53.3, 501.7), 1.0, {20});
        const auto hull = compareScenarios(straightTube(50, 1000, 3.3, 501.7), straightTube(50, 1000, 53.3, 501.7), 1.0,
            {20}, TubeMembership::ConvexHull);
        QCOMPARE(hull[0].first, swept[0].first);
        QCOMPARE(hull[0].unchanged, swept[0].unchanged);
        // A tube whose radius jumps 10 -> 60 between two points: spheres of
        // linearly growing radius sweep exactly the tangent cone, so here
        // too both agree, and both have the hull's exact volume.
        TrajectoryStatistics st = straightTube(10, 100, 0, 0, 2);
        st.covariance[1] = Eigen::Matrix3d::Identity() * 3600.0;
        const VoxelSet vs = voxelizeTube(SigmaTube(st, 1.0), 4.0);
        const VoxelSet vh = voxelizeTube(SigmaTube(st, 1.0, TubeMembership::ConvexHull), 4.0);
        const VoxelComparison c = compareVoxels(vs, vh);
        QCOMPARE(c.removed, 0L);
        QVERIFY(c.added <= 2); // cells on the surface may flip
        // Exact volume of the hull of two spheres (r 10 and 60, 100 apart):
        // the tangent cone's frustum plus the two spherical caps outside it.
        const double r0 = 10, r1 = 60, d = 100, sa = (r1 - r0) / d, ca = std::sqrt(1 - sa * sa);
        const double x0 = -r0 * sa, x1 = d - r1 * sa; // tangent circles' axial positions
        const double a0 = r0 * ca, a1 = r1 * ca;      // and radii
        const double frustum = M_PI * (x1 - x0) / 3.0 * (a0 * a0 + a0 * a1 + a1 * a1);
        auto cap = [](double r, double h) { return M_PI * h * h * (3 * r - h) / 3.0; };
        const double hullVolume = frustum + cap(r0, r0 + x0) + cap(r1, r1 - (x1 - d));
        QVERIFY2(std::fabs(vh.volume() / hullVolume - 1.0) < 0.03,
            qPrintable(QString("%1 vs %2").arg(vh.volume()).arg(hullVolume)));
    }

    void widerScenarioAddsCells()
    {
        // Same axis, radius 50 -> 60: nothing removed (up to the grid), 44 % added.
        const auto rows = compareScenarios(straightTube(50, 1000, 0, 0), straightTube(60, 1000, 0, 0), 1.0, {5});
        const double added = 100.0 * (tubeVolume(60, 1000) - tubeVolume(50, 1000)) / tubeVolume(50, 1000);
        QVERIFY(rows[0].removedPct < 0.5);
        QVERIFY2(std::fabs(rows[0].addedPct - added) < 3.0, qPrintable(QString::number(rows[0].addedPct)));
    }
};

QTEST_GUILESS_MAIN(TestVoxel)
#include "test_voxel.moc"
