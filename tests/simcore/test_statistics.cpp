// Trajectory statistics against hand cases: time-cue alignment, mean and
// covariance of synthetic ensembles, ellipsoids, the tube, slices,
// percentiles and landing ellipses; a regression on the original's
// 100-run CSV export.
#include <QtTest>

#include <cmath>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

#include "simcore/formats/csv.h"
#include "simcore/core/rng.h"
#include "simcore/statistics/statistics.h"

using namespace simcore;

namespace {

Track line(int run, const std::vector<std::array<double, 5>>& pts) // t, e, n, z, phase
{
    Track t;
    t.run = run;
    t.stage = "SingleStage";
    for (const auto& p : pts) {
        TrackPoint q;
        q.time = p[0];
        q.east = p[1];
        q.north = p[2];
        q.altitude = p[3];
        q.phase = static_cast<int>(p[4]);
        t.points.push_back(q);
    }
    return t;
}

/// Straight track along +x from 0 to 1000 m in 100 s, offset by (dy, dz).
Track offsetTrack(int run, double dx, double dy, double dz)
{
    return line(run, {{0, dx, dy, 500 + dz, 0}, {100, 1000 + dx, dy, 500 + dz, 0}});
}

} // namespace

class TestStatistics : public QObject {
    Q_OBJECT
private slots:
    void timeCueAlignment()
    {
        // Nominal: apogee (phase change) at 10 s of 30 s -> tau 1/3.
        TrackSet s;
        s.tracks.push_back(line(0, {{0, 0, 0, 0, 0}, {10, 0, 0, 100, 0}, {10, 0, 0, 100, 1}, {30, 20, 0, 0, 1}}));
        // A run with apogee at 20 s of 40 s, position linear in time per phase.
        s.tracks.push_back(line(1, {{0, 0, 0, 0, 0}, {20, 0, 0, 200, 1}, {40, 40, 0, 0, 1}}));
        AlignmentOptions o;
        o.points = 4; // tau = 0, 1/3, 2/3, 1
        const AlignedEnsemble a = alignTracks(s, o);
        QCOMPARE(a.size(), 2L);
        QCOMPARE(a.phaseTau.size(), std::size_t(3));
        QVERIFY(std::fabs(a.phaseTau[1] - 1.0 / 3.0) < 1e-12);
        // Run 1 at tau 1/3 is at its own apogee (t = 20), at tau 2/3 at t = 30.
        QVERIFY((a.point(1, 1) - Eigen::Vector3d(0, 0, 200)).norm() < 1e-9);
        QVERIFY((a.point(1, 2) - Eigen::Vector3d(20, 0, 100)).norm() < 1e-9);
        QVERIFY((a.point(1, 3) - Eigen::Vector3d(40, 0, 0)).norm() < 1e-9);
        QVERIFY((a.point(0, 1) - Eigen::Vector3d(0, 0, 100)).norm() < 1e-9);
        QVERIFY((a.point(0, 2) - Eigen::Vector3d(10, 0, 50)).norm() < 1e-9);
        // Row layout is the paper's [x..., y..., z...].
        QCOMPARE(a.data(1, 2 * 4 + 1), 200.0);
    }

    void differentPhaseCountsAlignOnSharedCues()
    {
        TrackSet s;
        s.tracks.push_back(line(0, {{0, 0, 0, 0, 0}, {10, 0, 0, 100, 1}, {20, 0, 0, 50, 2}, {40, 0, 0, 0, 2}}));
        // Ballistic: no deployment, one phase change only.
        s.tracks.push_back(line(1, {{0, 0, 0, 0, 0}, {10, 0, 0, 100, 1}, {15, 0, 0, 0, 1}}));
        AlignmentOptions o;
        o.points = 5; // 0, .25, .5, .75, 1 ; nominal cues 0.25, 0.5
        const AlignedEnsemble a = alignTracks(s, o);
        QVERIFY((a.point(1, 1) - Eigen::Vector3d(0, 0, 100)).norm() < 1e-9);    // shared cue (apogee)
        QVERIFY((a.point(1, 4) - Eigen::Vector3d(0, 0, 0)).norm() < 1e-9);      // both end at landing
        QVERIFY(std::fabs(a.point(1, 2).z() - 100.0 * (1 - 1.0 / 3.0)) < 1e-9); // tau .5 of [.25, 1] -> t = 10 + 5/3
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, alignTracks(TrackSet{}, o));
        AlignmentOptions other = o;
        other.stage = "Booster";
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, alignTracks(s, other));
    }

    void meanAndCovarianceOfAKnownEnsemble()
    {
        // Offsets (+-1 in east... ) chosen so that the moments are exact:
        // east {1,-1,0,0}, north {0,0,2,-2}, altitude {0,0,0,0} + (3,-3 correl.)
        TrackSet s;
        const double off[4][3] = {{1, 0, 3}, {-1, 0, -3}, {0, 2, 0}, {0, -2, 0}};
        for (int r = 0; r < 4; ++r)
            s.tracks.push_back(offsetTrack(r, off[r][0], off[r][1], off[r][2]));
        AlignmentOptions al;
        al.points = 11;
        StatisticsOptions so;
        so.fullCovariance = true;
        const TrajectoryStatistics st = trajectoryStatistics(s, al, so);
        QCOMPARE(st.count, 4L);
        for (int j = 0; j < 11; ++j) {
            QVERIFY((st.mean[j] - Eigen::Vector3d(100.0 * j, 0, 500)).norm() < 1e-9);
            Eigen::Matrix3d pop;
            pop << 0.5, 0, 1.5, 0, 2, 0, 1.5, 0, 4.5; // sum(d d^T) / 4
            QVERIFY((st.populationCovariance[j] - pop).cwiseAbs().maxCoeff() < 1e-9);
            QVERIFY((st.sampleCovariance[j] - pop * 4.0 / 3.0).cwiseAbs().maxCoeff() < 1e-9);
            // pop is singular (east and altitude perfectly correlated): the
            // floored block is positive definite and otherwise unchanged.
            Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(st.covariance[j]);
            QVERIFY(es.eigenvalues().minCoeff() >= 1e-4 * 0.999);
            QVERIFY((st.covariance[j] - pop).cwiseAbs().maxCoeff() < 2e-4);
        }
        QCOMPARE(st.fullCovariance.rows(), Eigen::Index(33));
        // Cross-covariance of east at tau 0 with altitude at tau 1: 1.5.
        QVERIFY(std::fabs(st.fullCovariance(0, 2 * 11 + 10) - 1.5) < 1e-9);
        StatisticsOptions sample;
        sample.sampleCovariance = true;
        const TrajectoryStatistics ss = trajectoryStatistics(s, al, sample);
        QVERIFY(std::fabs(ss.covariance[3](1, 1) - 8.0 / 3.0) < 1e-3);
    }

    void largeRandomEnsembleRecoversItsCovariance()
    {
        // Tracks offset by a draw from N(0, C): the estimate converges to C.
        Eigen::Matrix3d c;
        c << 100, 30, 0, 30, 25, -5, 0, -5, 4;
        const Eigen::Matrix3d l = c.llt().matrixL();
        Rng rng(77, 0);
        TrackSet s;
        for (int r = 0; r < 20000; ++r) {
            const Eigen::Vector3d d = l * Eigen::Vector3d(rng.normal(), rng.normal(), rng.normal());
            s.tracks.push_back(offsetTrack(r, d.x(), d.y(), d.z()));
        }
        AlignmentOptions al;
        al.points = 5;
        const TrajectoryStatistics st = trajectoryStatistics(s, al);
        QVERIFY((st.covariance[2] - c).cwiseAbs().maxCoeff() < 3.0); // standard error ~1.4 on the 100
        QVERIFY(std::fabs(st.covariance[2](2, 2) - 4.0) < 0.15);
        QVERIFY(std::fabs(st.mean[2].y()) < 0.1);
    }

    void ellipsoidAndTube()
    {
        Eigen::Matrix3d c = Eigen::Vector3d(16, 4, 1).asDiagonal();
        const Ellipsoid e = sigmaEllipsoid(Eigen::Vector3d(1, 2, 3), c, 2.0);
        QVERIFY(std::fabs(e.radii[2] - 8.0) < 1e-12 && std::fabs(e.radii[0] - 2.0) < 1e-12);
        QVERIFY(e.contains(Eigen::Vector3d(1 + 7.9, 2, 3)));
        QVERIFY(!e.contains(Eigen::Vector3d(1 + 8.1, 2, 3)));
        QVERIFY(!e.contains(Eigen::Vector3d(1, 2 + 4.1, 3)));

        // A straight tube of radius 10 (1 sigma) from x = 0 to 1000.
        TrajectoryStatistics st;
        st.points = 2;
        st.mean = {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1000, 0, 0)};
        st.covariance = {Eigen::Matrix3d::Identity() * 100.0, Eigen::Matrix3d::Identity() * 100.0};
        const SigmaTube t(st, 1.0);
        QVERIFY(t.contains(Eigen::Vector3d(500, 9.9, 0)));
        QVERIFY(!t.contains(Eigen::Vector3d(500, 10.1, 0)));
        QVERIFY(t.contains(Eigen::Vector3d(500, 7, 7)));
        QVERIFY(!t.contains(Eigen::Vector3d(500, 7.1, 7.1)));
        QVERIFY(t.contains(Eigen::Vector3d(-9.9, 0, 0))); // round end cap
        QVERIFY(!t.contains(Eigen::Vector3d(-7.5, 7.5, 0)));
        // Growing radius 10 -> 30: at the middle the swept radius is 20
        // (the convex hull's is 20 too: equal-shape-interpolation is exact
        // for coaxial spheres, up to the cone's slant).
        st.covariance[1] = Eigen::Matrix3d::Identity() * 900.0;
        const SigmaTube g(st, 1.0);
        QVERIFY(g.contains(Eigen::Vector3d(500, 19.8, 0)));
        QVERIFY(!g.contains(Eigen::Vector3d(500, 20.5, 0)));
        // k scales the tube.
        const SigmaTube t3(st, 3.0);
        QVERIFY(t3.contains(Eigen::Vector3d(500, 59, 0)));
    }

    void exactConvexHullMembership()
    {
        // A flat ellipsoid along north at the origin and one along up 10 m
        // east: the midpoint of their tips is in the hull, not in the swept set.
        TrajectoryStatistics st;
        st.points = 2;
        st.mean = {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(10, 0, 0)};
        st.covariance = {Eigen::Vector3d(1, 1e4, 1).asDiagonal(), Eigen::Vector3d(1, 1, 1e4).asDiagonal()};
        const SigmaTube swept(st, 1.0), hull(st, 1.0, TubeMembership::ConvexHull);
        const Eigen::Vector3d mid(5, 49.5, 49.5);
        QVERIFY(!swept.contains(mid));
        QVERIFY(hull.contains(mid));
        QVERIFY(!hull.contains(Eigen::Vector3d(5, 60, 60))); // y + z > 101: beyond any combination
        QVERIFY(hull.contains(Eigen::Vector3d(5, 0, 0)));
        QVERIFY(!hull.contains(Eigen::Vector3d(5, 0, 0) + Eigen::Vector3d(0, -70, -70)));
        // Property: every convex combination of points of the two ellipsoids
        // is inside; swept membership implies hull membership.
        Rng rng(31, 0);
        const Eigen::Matrix3d l0 = st.covariance[0].llt().matrixL(), l1 = st.covariance[1].llt().matrixL();
        int sweptIn = 0;
        for (int i = 0; i < 2000; ++i) {
            Eigen::Vector3d u0(rng.normal(), rng.normal(), rng.normal()), u1(rng.normal(), rng.normal(), rng.normal());
            u0 *= 0.999 * std::cbrt(rng.uniform()) / u0.norm();
            u1 *= 0.999 * std::cbrt(rng.uniform()) / u1.norm();
            const double s = rng.uniform();
            const Eigen::Vector3d p = (1 - s) * (st.mean[0] + l0 * u0) + s * (st.mean[1] + l1 * u1);
            QVERIFY2(hull.contains(p), qPrintable(QString("combination %1").arg(i)));
            const Eigen::Vector3d q(10 * rng.uniform(), 120 * rng.uniform() - 60, 120 * rng.uniform() - 60);
            if (swept.contains(q)) {
                ++sweptIn;
                QVERIFY(hull.contains(q));
            }
        }
        QVERIFY(sweptIn > 10);
        // Same-shape neighbours: the two memberships agree (the swept set is the hull).
        TrajectoryStatistics round;
        round.points = 2;
        round.mean = {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(100, 0, 0)};
        round.covariance = {Eigen::Matrix3d::Identity() * 100.0, Eigen::Matrix3d::Identity() * 100.0};
        const SigmaTube a(round, 1.0), b(round, 1.0, TubeMembership::ConvexHull);
        for (int i = 0; i < 2000; ++i) {
            const Eigen::Vector3d q(140 * rng.uniform() - 20, 30 * rng.uniform() - 15, 30 * rng.uniform() - 15);
            const Eigen::Vector3d r = q - Eigen::Vector3d(std::clamp(q.x(), 0.0, 100.0), 0, 0);
            if (std::fabs(r.norm() - 10.0) > 1e-6) // off the boundary
                QCOMPARE(a.contains(q), b.contains(q));
        }
    }

    void sliceOfAVerticalTubeIsAnEllipse()
    {
        TrajectoryStatistics st;
        st.points = 2;
        st.mean = {Eigen::Vector3d(50, -20, 0), Eigen::Vector3d(50, -20, 1000)};
        const Eigen::Matrix3d c = Eigen::Vector3d(100, 25, 1).asDiagonal(); // semi-axes 10 and 5
        st.covariance = {c, c};
        const SigmaTube t(st, 1.0);
        const auto loops = tubeSlice(t, 400.0, 0.1);
        QCOMPARE(loops.size(), std::size_t(1));
        const double area = std::fabs(loops[0].area());
        QVERIFY2(std::fabs(area / (M_PI * 50.0) - 1.0) < 0.02, qPrintable(QString::number(area)));
        QVERIFY(loops[0].contains(Eigen::Vector2d(50, -20)));
        QVERIFY(!loops[0].contains(Eigen::Vector2d(50, -14)));
        QVERIFY(tubeSlice(t, 1200.0).empty());
    }

    void sliceResolvesNarrowAscentAndWideDescent()
    {
        // Up a 1 m tube at x = 0, across the top, down a 50 m tube at x = 500:
        // at 400 m two loops, each traced on its own grid.
        TrajectoryStatistics st;
        st.points = 4;
        st.mean = {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(0, 0, 1000), Eigen::Vector3d(500, 0, 1000),
            Eigen::Vector3d(500, 0, 0)};
        const Eigen::Matrix3d narrow = Eigen::Matrix3d::Identity(), wide = Eigen::Matrix3d::Identity() * 2500.0;
        st.covariance = {narrow, narrow, wide, wide};
        const auto loops = tubeSlice(SigmaTube(st, 1.0), 400.0);
        QCOMPARE(loops.size(), std::size_t(2));
        std::vector<double> areas{std::fabs(loops[0].area()), std::fabs(loops[1].area())};
        std::sort(areas.begin(), areas.end());
        QVERIFY2(std::fabs(areas[0] / M_PI - 1.0) < 0.05, qPrintable(QString::number(areas[0])));
        QVERIFY2(std::fabs(areas[1] / (M_PI * 2500.0) - 1.0) < 0.05, qPrintable(QString::number(areas[1])));
    }

    void percentilesAndQuantities()
    {
        const QuantityStats q = quantityStats({5, 1, 4, 2, 3, std::nan("")});
        QCOMPARE(q.count, 5L);
        QCOMPARE(q.mean, 3.0);
        QVERIFY(std::fabs(q.std - std::sqrt(2.5)) < 1e-12);
        QVERIFY(std::fabs(q.p05 - 1.2) < 1e-12);
        QCOMPARE(q.p50, 3.0);
        QVERIFY(std::fabs(q.p95 - 4.8) < 1e-12);
        QCOMPARE(q.min, 1.0);
        QCOMPARE(q.max, 5.0);
        QCOMPARE(percentile({10, 20}, 25), 12.5);
    }

    void landingEllipse()
    {
        // Points +-a u and +-b v with u at 30 degrees from east.
        const double a = 30, b = 10, th = 30 * M_PI / 180;
        const Eigen::Vector2d u(std::cos(th), std::sin(th)), v(-std::sin(th), std::cos(th));
        const Eigen::Vector2d c(100, 200);
        const std::vector<Eigen::Vector2d> pts{c + a * u, c - a * u, c + b * v, c - b * v};
        const LandingStatistics ls = landingStatistics(pts, Eigen::Vector2d::Zero());
        QVERIFY((ls.mean - c).norm() < 1e-9);
        QCOMPARE(ls.ellipses.size(), std::size_t(3));
        // Sample covariance along u: 2 a^2 / 3.
        QVERIFY(std::fabs(ls.ellipses[0].semiMajor - std::sqrt(2 * a * a / 3)) < 1e-9);
        QVERIFY(std::fabs(ls.ellipses[0].semiMinor - std::sqrt(2 * b * b / 3)) < 1e-9);
        QVERIFY(std::fabs(ls.ellipses[2].semiMajor - 3 * std::sqrt(2 * a * a / 3)) < 1e-9);
        QVERIFY(std::fabs(ls.ellipses[0].angleDeg - 30.0) < 1e-6);
        QVERIFY(std::fabs(ls.ellipses[0].azimuthDeg - 60.0) < 1e-6);
        QVERIFY(std::fabs(ls.ellipses[1].probability - (1 - std::exp(-2.0))) < 1e-12);
        QVERIFY(std::fabs(ls.range.mean - (pts[0].norm() + pts[1].norm() + pts[2].norm() + pts[3].norm()) / 4) < 1e-9);
    }

    void originalExportRegression()
    {
        // The original's 100-run CSV: every run starts at the pad, and the
        // statistics reproduce the nominal's end, the ensemble's size and the
        // landing scatter.
        const TrackSet s = readTrajectoryCsv(std::string(ROCKETSIM_TEST_DATA_DIR) + "/crs/rocket_trajectories.csv");
        QCOMPARE(s.tracks.size(), std::size_t(100));
        const AlignedEnsemble a = alignTracks(s);
        QCOMPARE(a.size(), 100L);
        QCOMPARE(a.phaseTau.size(), std::size_t(4)); // phases 0, 1, 2 -> cues at 0, apogee, deployment, 1
        const Track& nom = s.tracks.front();
        QCOMPARE(nom.run, 0);
        QVERIFY((a.point(0, 99) -
                    Eigen::Vector3d(nom.points.back().east, nom.points.back().north, nom.points.back().altitude))
                    .norm() < 1e-9);
        for (long n = 0; n < a.size(); ++n)
            QVERIFY(a.point(n, 0).norm() < 1.0);
        const TrajectoryStatistics st = computeStatistics(a);
        // The last aligned point is each run's landing: its mean and
        // population covariance by the two-pass textbook formulas, written
        // here from the CSV's end points.
        const Eigen::Matrix3d& cl = st.populationCovariance[99];
        {
            Eigen::Vector3d mean = Eigen::Vector3d::Zero();
            for (const Track& t : s.tracks)
                mean += Eigen::Vector3d(t.points.back().east, t.points.back().north, t.points.back().altitude) / 100.0;
            Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
            for (const Track& t : s.tracks) {
                const Eigen::Vector3d d =
                    Eigen::Vector3d(t.points.back().east, t.points.back().north, t.points.back().altitude) - mean;
                cov += d * d.transpose() / 100.0;
            }
            QVERIFY2(
                (st.mean[99] - mean).norm() < 1e-9, qPrintable(QString("%1 %2").arg(st.mean[99].x()).arg(mean.x())));
            QVERIFY((cl - cov).cwiseAbs().maxCoeff() < 1e-9 * cov.cwiseAbs().maxCoeff());
            QVERIFY(cov(0, 0) > 1.0 && cov(1, 1) > 1.0); // the runs scatter: the comparison is not of zeros
        }
        const auto land = landingPoints(s);
        QCOMPARE(land.size(), std::size_t(100));
        QCOMPARE(land.front().x(), 218.811);
        const LandingStatistics ls = landingStatistics(land);
        QVERIFY(std::fabs(ls.mean.x() - st.mean[99].x()) < 1e-6);
        qInfo("original export: landing mean (%.1f, %.1f) m, 1-sigma ellipse %.1f x %.1f m at %.1f deg", ls.mean.x(),
            ls.mean.y(), ls.ellipses[0].semiMajor, ls.ellipses[0].semiMinor, ls.ellipses[0].angleDeg);
    }
};

QTEST_GUILESS_MAIN(TestStatistics)
#include "test_statistics.moc"
