// Multi-modal detection: two families of tracks are found as two clusters
// with their mean tracks; a single Gaussian family stays one cluster.
#include <QtTest>

#include <cmath>

#include "simcore/core/rng.h"
#include "simcore/statistics/statistics.h"

using namespace simcore;

namespace {

/// A climb to 1000 m drifting east by `drift` m at landing, plus noise.
Track family(int run, double drift, Rng& rng, double noise)
{
    Track t;
    t.run = run;
    t.stage = "SingleStage";
    const double de = noise * rng.normal(), dn = noise * rng.normal();
    for (int i = 0; i <= 20; ++i) {
        TrackPoint p;
        p.time = i;
        const double f = i / 20.0;
        p.east = drift * f + de * f;
        p.north = dn * f;
        p.altitude = 1000.0 * std::sin(M_PI * f);
        p.phase = i >= 10 ? 1 : 0;
        t.points.push_back(p);
    }
    return t;
}

} // namespace

class TestCluster : public QObject {
    Q_OBJECT
private slots:
    void twoFamiliesAreTwoClusters()
    {
        Rng rng(5, 0);
        TrackSet s;
        for (int r = 0; r < 300; ++r)
            s.tracks.push_back(family(r, r % 3 == 0 ? 800.0 : 0.0, rng, 20.0)); // 100 tracks far east
        const AlignedEnsemble a = alignTracks(s);
        const ClusterResult c = findClusters(a);
        QVERIFY(c.multiModal());
        QCOMPARE(c.clusters.size(), std::size_t(2));
        QCOMPARE(c.clusters[0].runs.size(), std::size_t(200));
        QCOMPARE(c.clusters[1].runs.size(), std::size_t(100));
        for (int run : c.clusters[1].runs)
            QCOMPARE(run % 3, 0);
        // Mean track of the eastern family ends near (800, 0).
        QVERIFY(std::fabs(c.clusters[1].meanTrack.back().x() - 800.0) < 10.0);
        QVERIFY(std::fabs(c.clusters[0].meanTrack.back().x()) < 10.0);
    }

    void oneGaussianFamilyIsOneCluster()
    {
        Rng rng(6, 0);
        TrackSet s;
        for (int r = 0; r < 500; ++r)
            s.tracks.push_back(family(r, 0.0, rng, 50.0));
        const ClusterResult c = findClusters(alignTracks(s));
        QCOMPARE(c.clusters.size(), std::size_t(1));
        QCOMPARE(c.clusters[0].runs.size(), std::size_t(500));
    }

    void threeFamiliesAndTheMaximum()
    {
        Rng rng(8, 0);
        TrackSet s;
        for (int r = 0; r < 300; ++r)
            s.tracks.push_back(family(r, (r % 3) * 600.0, rng, 15.0));
        const AlignedEnsemble a = alignTracks(s);
        QCOMPARE(findClusters(a).clusters.size(), std::size_t(3));
        ClusterOptions two;
        two.maxClusters = 2;
        QCOMPARE(findClusters(a, two).clusters.size(), std::size_t(2));
        // A tiny family below the minimum share is not a cluster of its own.
        TrackSet t;
        for (int r = 0; r < 400; ++r)
            t.tracks.push_back(family(r, r < 2 ? 900.0 : 0.0, rng, 15.0));
        QCOMPARE(findClusters(alignTracks(t)).clusters.size(), std::size_t(1));
    }
};

QTEST_GUILESS_MAIN(TestCluster)
#include "test_cluster.moc"
