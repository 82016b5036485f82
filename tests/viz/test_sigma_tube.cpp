// The sigma-tube field the viewers draw, against analytic shapes (sphere,
// cylinder, ellipse) and against simcore's own membership test.
#include <QtTest>

#include <cmath>
#include <random>

#include <Eigen/LU>

#include "simcore/statistics/statistics.h"
#include "viz/sigma_tube.h"

using namespace viz;

namespace {

// Two identical points: the region is one ellipsoid.
SigmaTubeData ellipsoidData(const Eigen::Vector3d& sd, double k)
{
    const Eigen::Matrix3d c = sd.cwiseProduct(sd).asDiagonal();
    return SigmaTubeData{{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()}, {c, c}, k};
}

// A vertical straight tube from 0 to `height` with isotropic sigma.
SigmaTubeData cylinderData(double sigma, double height, double k, int points = 11)
{
    SigmaTubeData d;
    d.k = k;
    for (int i = 0; i < points; ++i) {
        d.mean.emplace_back(0, 0, height * i / (points - 1));
        d.covariance.push_back(Eigen::Matrix3d::Identity() * sigma * sigma);
    }
    return d;
}

double polygonArea(const Polyline2D& p)
{
    double a = 0;
    for (size_t i = 0; i + 1 < p.size(); ++i)
        a += p[i].x() * p[i + 1].y() - p[i + 1].x() * p[i].y();
    a += p.back().x() * p.front().y() - p.front().x() * p.back().y();
    return std::abs(a) / 2;
}

} // namespace

class TestSigmaTube : public QObject {
    Q_OBJECT
private slots:
    void ellipsoidDistanceIsMahalanobis()
    {
        const SigmaTube t(ellipsoidData({10, 20, 40}, 1.0));
        QVERIFY(std::abs(t.distance({10, 0, 0}) - 1.0) < 1e-9);
        QVERIFY(std::abs(t.distance({0, -40, 0}) - 2.0) < 1e-9);
        // (5/10)^2 + (10/20)^2 + (20/40)^2 = 0.75
        QVERIFY(std::abs(t.distance({5, 10, 20}) - std::sqrt(0.75)) < 1e-9);
        QVERIFY(t.contains({9.9, 0, 0}));
        QVERIFY(!t.contains({10.1, 0, 0}));
        QVERIFY(!t.contains({0, 0, 40.5}));
    }
    void boundsOfEllipsoidAreKSigma()
    {
        const SigmaTube t(ellipsoidData({10, 20, 40}, 2.0));
        Eigen::Vector3d lo, hi;
        t.bounds(&lo, &hi);
        QVERIFY((hi - Eigen::Vector3d(20, 40, 80)).norm() < 1e-9);
        QVERIFY((lo + Eigen::Vector3d(20, 40, 80)).norm() < 1e-9);
    }
    void straightTubeIsACylinder()
    {
        const SigmaTube t(cylinderData(10.0, 1000.0, 1.0));
        // Between the mean points the swept ellipsoids keep radius k sigma.
        QVERIFY(t.contains({9.5, 0, 475}));
        QVERIFY(!t.contains({10.5, 0, 475}));
        QVERIFY(t.contains({0, -9.5, 333}));
        QVERIFY(std::abs(t.distance({7, 0, 555}) - 0.7) < 1e-9);
    }
    void blockCountMatchesSphereVolume()
    {
        // Sphere of radius 100 m in blocks of 10 m: 4/3 pi 100^3 / 10^3 = 4188.8.
        const SigmaTube t(ellipsoidData({50, 50, 50}, 2.0));
        const auto cells = t.blockCentres(10.0);
        QVERIFY2(std::abs(static_cast<double>(cells.size()) - 4188.8) < 0.03 * 4188.8,
            qPrintable(QString::number(cells.size())));
        for (const auto& c : cells)
            QVERIFY(c.norm() <= 100.0 + 1e-9);
        // Blocks are anchored at the origin: centres at odd multiples of b/2.
        QCOMPARE(std::fmod(std::abs(cells.front().x()), 10.0), 5.0);
    }
    void sliceOfCylinderIsACircle()
    {
        const SigmaTube t(cylinderData(20.0, 1000.0, 1.0));
        const auto loops = t.slice(500.0, 1.0);
        QCOMPARE(loops.size(), size_t(1));
        const double area = polygonArea(loops[0]);
        QVERIFY2(std::abs(area - M_PI * 400.0) < 0.03 * M_PI * 400.0, qPrintable(QString::number(area)));
        QVERIFY(t.slice(1200.0, 1.0).empty());
    }
    void gridSamplesTheField()
    {
        const SigmaTube t(ellipsoidData({10, 10, 10}, 1.0));
        const FieldGrid g = t.sampleGrid(2.0, 3.0);
        QVERIFY(g.nx > 10 && g.ny > 10 && g.nz > 10);
        // Every grid value equals the direct distance (capped).
        for (int l = 0; l < g.nz; l += 3)
            for (int j = 0; j < g.ny; j += 3)
                for (int i = 0; i < g.nx; i += 3) {
                    const Eigen::Vector3d p = g.origin + Eigen::Vector3d(i, j, l) * g.spacing;
                    QVERIFY(std::abs(g.at(i, j, l) - std::min(t.distance(p), 3.0)) < 1e-4);
                }
    }
    void agreesWithSimcoreMembership()
    {
        // A curved, anisotropic tube: the rendered region and the one
        // simcore counts in its voxels must be the same set of points.
        simcore::TrajectoryStatistics st;
        for (int i = 0; i < 40; ++i) {
            const double s = i / 39.0;
            st.mean.emplace_back(300 * s * s, 100 * s, 2000 * std::sin(M_PI * s));
            Eigen::Matrix3d c = Eigen::Matrix3d::Zero();
            c(0, 0) = std::pow(5 + 60 * s, 2);
            c(1, 1) = std::pow(5 + 30 * s, 2);
            c(2, 2) = std::pow(5 + 20 * s, 2);
            c(0, 1) = c(1, 0) = 0.3 * std::sqrt(c(0, 0) * c(1, 1));
            st.covariance.push_back(c);
        }
        const simcore::SigmaTube ref(st, 1.0);
        const SigmaTube mine(SigmaTubeData{st.mean, st.covariance, 1.0});
        std::mt19937 rng(7);
        std::uniform_real_distribution<double> ux(-150, 450), uy(-100, 200), uz(-50, 2100);
        int agree = 0, inside = 0;
        const int n = 4000;
        for (int i = 0; i < n; ++i) {
            const Eigen::Vector3d p(ux(rng), uy(rng), uz(rng));
            const bool a = ref.contains(p), b = mine.contains(p);
            agree += a == b;
            inside += a;
        }
        QVERIFY(inside > 100); // the sample does probe the region
        // The sub-sampled sweep differs only in thin slivers at the boundary.
        QVERIFY2(agree >= n * 0.995, qPrintable(QString("%1 of %2 agree").arg(agree).arg(n)));
    }
    void ellipseOutlineIsAtKSigma()
    {
        Eigen::Matrix2d c;
        c << 400, 120, 120, 100;
        const auto e = ellipseOutline({10, -5}, c, 2.0, 36);
        QCOMPARE(e.size(), size_t(37));
        const Eigen::Matrix2d inv = c.inverse();
        for (const auto& p : e) {
            const Eigen::Vector2d d = p - Eigen::Vector2d(10, -5);
            QVERIFY(std::abs(std::sqrt(d.dot(inv * d)) - 2.0) < 1e-9);
        }
        QVERIFY(landingEllipse({{1, 1}}, 1.0).empty());
        // Four landings at (+-1, 0), (0, +-1): mean 0, sample covariance
        // (n - 1 = 3) 2/3 on the diagonal, so the 1-sigma ellipse is a circle
        // of radius sqrt(2/3) = 0.8165 (the population's would be 0.7071).
        for (const auto& p : landingEllipse({{1, 0}, {-1, 0}, {0, 1}, {0, -1}}, 1.0, 36))
            QVERIFY(std::abs(p.norm() - std::sqrt(2.0 / 3.0)) < 1e-12);
    }
    void badInputIsRejected()
    {
        SigmaTubeData d = cylinderData(1, 10, 1);
        d.covariance.pop_back();
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, SigmaTube{d});
        d = cylinderData(1, 10, 1);
        d.mean[3].x() = std::nan("");
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, SigmaTube{d});
        d = cylinderData(1, 10, -1);
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, SigmaTube{d});
        const SigmaTube ok(cylinderData(1, 10, 1));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, ok.blockCentres(0.0));
        // Empty data: an empty region, no crash.
        const SigmaTube empty(SigmaTubeData{});
        QVERIFY(empty.blockCentres(1.0).empty());
        QVERIFY(empty.slice(0.0, 1.0).empty());
    }
};

QTEST_GUILESS_MAIN(TestSigmaTube)
#include "test_sigma_tube.moc"
