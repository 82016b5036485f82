// 'rocketsim-cli study DIR' with a few runs per scenario: the four CSV
// files, comparison.json's structure and the scenarios' physics (parachute
// failure lands sooner).
#include <QtTest>

#include "cli_runner.h"

#include "simcore/formats/csv.h"
#include "simcore/core/json.h"

using namespace simcore;
using namespace clitest;

namespace {

} // namespace

class TestCliStudy : public QObject {
    Q_OBJECT
private:
    QTemporaryDir mDir;

private slots:
    void smallStudy()
    {
        const QString dir = mDir.filePath("study");
        const Run r = cli({"study", dir, "--runs", "16", "--seed", "2", "--resources", ROCKETSIM_RESOURCES_DIR});
        QVERIFY2(r.code == 0, qPrintable(r.err + r.out));
        QVERIFY(r.out.contains("versus the strong southerly wind"));
        QVERIFY(r.out.contains("paper"));
        for (const char* name : {"standard", "wind", "parachute_failure", "thrust"}) {
            const TrackSet ts = readTrajectoryCsv((dir + "/" + name + ".csv").toStdString());
            QCOMPARE(ts.tracks.size(), std::size_t(16));
        }
        const Json j = readJson(dir + "/comparison.json");
        for (const char* sc : {"wind", "parachute_failure", "thrust"}) {
            const Json* s = j.find(sc);
            QVERIFY2(s && s->find("blocks"), sc);
            for (const char* b : {"100", "50", "20"}) {
                const Json* o = s->find("blocks")->find(b);
                QVERIFY2(o, b);
                const double rem = o->find("removed_pct")->toNumber(), unch = o->find("unchanged_pct")->toNumber();
                QVERIFY(std::fabs(rem + unch - 100.0) < 1e-9);
                QVERIFY(o->find("added_pct")->toNumber() >= 0.0);
            }
        }
        // The strong wind moves the tube far more than a 5 % thrust spread.
        const double windUnch = j.find("wind")->find("blocks")->find("50")->find("unchanged_pct")->toNumber();
        const double thrustUnch = j.find("thrust")->find("blocks")->find("50")->find("unchanged_pct")->toNumber();
        QVERIFY2(windUnch < thrustUnch, qPrintable(QString("%1 %2").arg(windUnch).arg(thrustUnch)));
        // Without a canopy the rocket is down much sooner.
        const Json* scen = j.find("scenarios");
        const double tStd = scen->find("standard")->find("ensemble")->find("landing_time_s")->find("mean")->toNumber();
        const double tFail =
            scen->find("parachute_failure")->find("ensemble")->find("landing_time_s")->find("mean")->toNumber();
        QVERIFY2(tFail < 0.5 * tStd, qPrintable(QString("%1 %2").arg(tFail).arg(tStd)));

        for (const char* name : {"standard", "wind", "parachute_failure", "thrust"}) {
            const Json* c = scen->find(name)->find("clusters");
            QVERIFY2(c && c->isArray() && !c->toArray().empty(), name);
        }
        // The figures themselves (Table 5 against the paper, the standard
        // scenario against the original's 100-run export) are checked at the
        // paper's 100 runs in test_cli_study_table5.
    }

    void badArguments()
    {
        QCOMPARE(cli({"study"}).code, 2);
        QCOMPARE(cli({"study", mDir.filePath("x"), "--runs", "1"}).code, 2);
        const Run r = cli({"study", mDir.filePath("y"), "--resources", mDir.filePath("nowhere"), "--runs", "4"});
        QCOMPARE(r.code, 2);
        QVERIFY2(r.err.contains("nowhere") || r.err.contains("SimulationInput"), qPrintable(r.err));
        // A bad --mass-flow is a usage error before anything is flown or written.
        const Run m = cli({"study", mDir.filePath("z"), "--runs", "4", "--mass-flow", "impulse"});
        QCOMPARE(m.code, 2);
        QVERIFY2(m.err.contains("--mass-flow") && m.err.contains("'impulse'"), qPrintable(m.err));
        QVERIFY(!QFileInfo::exists(mDir.filePath("z")));
        QVERIFY(cli({"study", "--help"}).out.contains("--mass-flow velocity|momentum"));
    }
};

QTEST_GUILESS_MAIN(TestCliStudy)
#include "test_cli_study.moc"
