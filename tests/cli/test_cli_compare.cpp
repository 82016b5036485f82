// 'rocketsim-cli compare': Table 5 from two CSV exports: the identity case,
// a copy of the original's export moved by whole cells (whose table follows
// from A's cells alone), two path families, and bad input.
#include <QtTest>

#include "cli_runner.h"

#include <set>

#include "simcore/formats/csv.h"
#include "simcore/core/json.h"
#include "simcore/statistics/statistics.h"
#include "simcore/statistics/voxel.h"

using namespace simcore;
using namespace clitest;

namespace {

const QString kOriginal = QStringLiteral(ROCKETSIM_TEST_DATA_DIR "/crs/rocket_trajectories.csv");
const double kShiftEast = 50.0, kShiftUp = 100.0;

} // namespace

class TestCliCompare : public QObject {
    Q_OBJECT
private:
    QTemporaryDir mDir;
    QString mShifted;

private slots:
    void initTestCase()
    {
        QVERIFY(mDir.isValid());
        // The original export moved 50 m east and 100 m up, written with
        // this project's CSV writer.
        TrackSet s = readTrajectoryCsv(kOriginal.toStdString());
        mShifted = mDir.filePath("shifted.csv");
        TrajectoryCsvWriter w(mShifted.toStdString());
        for (Track t : s.tracks) {
            for (TrackPoint& p : t.points) {
                p.east += kShiftEast;
                p.altitude += kShiftUp;
            }
            w.addTrack(t);
        }
        w.finish();
    }

    void identicalEnsemblesAreUnchanged()
    {
        const QString json = mDir.filePath("same.json");
        const Run r = cli({"compare", kOriginal, kOriginal, "--json", json});
        QCOMPARE(r.code, 0);
        QVERIFY(r.out.contains("100 x 100 x 100"));
        const Json j = readJson(json);
        const Json* b = j.find("blocks");
        QVERIFY(b);
        for (const char* key : {"100", "50", "20"}) {
            const Json* o = b->find(key);
            QVERIFY2(o, key);
            QCOMPARE(o->find("unchanged_pct")->toNumber(), 100.0);
            QCOMPARE(o->find("added_pct")->toNumber(), 0.0);
            QCOMPARE(o->find("removed_pct")->toNumber(), 0.0);
        }
        QCOMPARE(j.find("a_tracks")->toNumber(), 100.0);
    }

    void shiftedEnsembleIsTheTranslatedTube()
    {
        // B is A moved by whole cells (50 m east, 100 m up; blocks 50 and
        // 25 m on a grid anchored at the origin), so B's tube is A's cells
        // moved by (1, 0, 2) resp. (2, 0, 4) cells. The expected table is
        // counted here from A's cells alone: |B| = |A|, unchanged = |A and
        // (A + shift)|, removed = added = |A| - unchanged.
        const QString json = mDir.filePath("shift.json");
        const Run r = cli({"compare", kOriginal, mShifted, "--json", json, "--sigma", "2", "--blocks", "50,25"});
        QCOMPARE(r.code, 0);
        const Json j = readJson(json);
        QCOMPARE(j.find("sigma")->toNumber(), 2.0);
        const TrajectoryStatistics a = trajectoryStatistics(readTrajectoryCsv(kOriginal.toStdString()));
        const SigmaTube tube(a, 2.0);
        const double blocks[] = {50, 25};
        const char* keys[] = {"50", "25"};
        for (int b = 0; b < 2; ++b) {
            const VoxelSet cells = voxelizeTube(tube, blocks[b]);
            const int di = static_cast<int>(kShiftEast / blocks[b]), dk = static_cast<int>(kShiftUp / blocks[b]);
            std::set<std::uint64_t> in(cells.keys().begin(), cells.keys().end());
            long both = 0;
            for (std::uint64_t key : cells.keys()) {
                int i = 0, jj = 0, k = 0;
                VoxelSet::unpack(key, i, jj, k);
                both += in.count(VoxelSet::pack(i - di, jj, k - dk)); // this cell of B is A's (i - di, j, k - dk)
            }
            const double n = static_cast<double>(cells.size());
            const Json* o = j.find("blocks")->find(keys[b]);
            QVERIFY(o);
            // The CSV rounds positions to 0.1 mm: a cell centre within that of
            // the tube's surface may flip, a few in 10^4.
            const double slack = std::max(2.0, 1e-3 * n);
            const QString what = QString("%1 m: %2 cells, %3 kept by the shift; CLI %4 / %5 / %6")
                                     .arg(keys[b])
                                     .arg(n)
                                     .arg(both)
                                     .arg(o->find("first_cells")->toNumber())
                                     .arg(o->find("second_cells")->toNumber())
                                     .arg(o->find("unchanged")->toNumber());
            qInfo("%s", qPrintable(what));
            QVERIFY2(std::fabs(o->find("first_cells")->toNumber() - n) <= slack, qPrintable(what));
            QVERIFY2(std::fabs(o->find("second_cells")->toNumber() - n) <= slack, qPrintable(what));
            QVERIFY2(std::fabs(o->find("unchanged")->toNumber() - both) <= slack, qPrintable(what));
            QVERIFY2(std::fabs(o->find("removed")->toNumber() - (n - both)) <= slack, qPrintable(what));
            QVERIFY2(std::fabs(o->find("added")->toNumber() - (n - both)) <= slack, qPrintable(what));
            QVERIFY2(std::fabs(o->find("unchanged_pct")->toNumber() - 100.0 * both / n) < 100.0 * slack / n,
                qPrintable(what));
            QVERIFY(
                std::fabs(o->find("removed_pct")->toNumber() + o->find("unchanged_pct")->toNumber() - 100.0) < 1e-9);
            // The check can fail: the shift keeps some cells, not all.
            QVERIFY2(both > 0.2 * n && both < 0.98 * n, qPrintable(what));
        }
    }

    void splitEnsembleIsReportedAsClusters()
    {
        // Two path families, 12 runs each: one flies 300 m east, one 300 m
        // west, with a metre of spread inside each family.
        QString csv = "INDEX,ID_STR,ID_STAGE_STR,TIME_SECONDS_DOUBLE,EASTINGS_METERS_DOUBLE,NORTHINGS_METERS_DOUBLE,"
                      "ALTITUDE_METERS_DOUBLE,DISTANCE_METERS_DOUBLE,EVENT_INT\n";
        int index = 0;
        for (int run = 0; run < 24; ++run) {
            const double side = run % 2 ? -1.0 : 1.0, jitter = 0.1 * (run / 2);
            for (int k = 0; k <= 20; ++k) {
                const double t = k, east = side * 15.0 * t + jitter * t / 20.0;
                const double alt = 100.0 * t - 5.0 * t * t;
                csv += QString("%1,%2,SingleStage,%3,%4,%5,%6,0,0\n")
                           .arg(index++)
                           .arg(run)
                           .arg(t)
                           .arg(east)
                           .arg(jitter)
                           .arg(alt);
            }
        }
        const QString path = mDir.filePath("split.csv"), json = mDir.filePath("split.json");
        QFile f(path);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write(csv.toUtf8());
        f.close();
        const Run r = cli({"compare", path, path, "--json", json});
        QCOMPARE(r.code, 0);
        QVERIFY2(r.err.contains("path families"), qPrintable(r.err));
        const Json j = readJson(json);
        const auto& a = j.find("a_clusters")->toArray();
        QCOMPARE(a.size(), std::size_t(2));
        QCOMPARE(a[0].toNumber(), 12.0);
        QCOMPARE(a[1].toNumber(), 12.0);
    }
    void badInput()
    {
        Run r = cli({"compare", kOriginal});
        QCOMPARE(r.code, 2);
        QVERIFY(r.err.contains("Usage"));
        r = cli({"compare", kOriginal, kOriginal, "--blocks", "100,x"});
        QCOMPARE(r.code, 2);
        QVERIFY2(r.err.contains("--blocks"), qPrintable(r.err));
        r = cli({"compare", kOriginal, kOriginal, "--sigma", "-1"});
        QCOMPARE(r.code, 2);
        const QString bad = mDir.filePath("bad.csv");
        QFile f(bad);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write("INDEX,ID_STR,ID_STAGE_STR,TIME_SECONDS_DOUBLE,EASTINGS_METERS_DOUBLE,NORTHINGS_METERS_DOUBLE,"
                "ALTITUDE_METERS_DOUBLE,DISTANCE_METERS_DOUBLE,EVENT_INT\n0,0,SingleStage,0,0,0,0,0,0\n"
                "1,0,SingleStage,abc,0,0,0,0,0\n");
        f.close();
        r = cli({"compare", kOriginal, bad});
        QCOMPARE(r.code, 2);
        QVERIFY2(r.err.contains("bad.csv:3"), qPrintable(r.err));
        r = cli({"compare", kOriginal, mDir.filePath("missing.csv")});
        QCOMPARE(r.code, 2);
        QVERIFY2(r.err.contains("missing.csv"), qPrintable(r.err));
    }
};

QTEST_GUILESS_MAIN(TestCliCompare)
#include "test_cli_compare.moc"
