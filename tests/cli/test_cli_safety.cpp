// run --runs N --keep-out/--recovery-area: landing probabilities with their
// Wilson intervals in the JSON summary, checked on polygons whose answer is
// known (one holding every landing, one holding none).
#include <QtTest>

#include "cli_runner.h"
#include "simcore/core/json.h"

using namespace clitest;

namespace {

const QString kInput = QStringLiteral(ROCKETSIM_TEST_DATA_DIR "/crs/SimulationInput.xml");

} // namespace

class TestCliSafety : public QObject {
    Q_OBJECT
private slots:
    void knownPolygons()
    {
        // The sample lands within a few km of the site: a 100 km square holds
        // every landing, a square 50 km away none.
        const Run r = cli({"run", kInput, "--runs", "30", "--seed", "2", "--quiet", "--summary", "-", "--keep-out",
            "-50000,-50000;50000,-50000;50000,50000;-50000,50000|"
            "50000,50000;51000,50000;51000,51000",
            "--recovery-area", "-50000,-50000;50000,-50000;50000,50000;-50000,50000"});
        QCOMPARE(r.code, 0);
        const simcore::Json j = simcore::Json::parse(r.out.toStdString());
        const simcore::Json* safety = j.find("safety");
        QVERIFY(safety);
        const auto& zones = safety->find("inside_keep_out")->toArray();
        QCOMPARE(zones.size(), std::size_t(2));
        const double total = zones[0].find("total")->toNumber();
        QCOMPARE(total, 30.0);
        QCOMPARE(zones[0].find("hits")->toNumber(), 30.0);
        QCOMPARE(zones[0].find("p")->toNumber(), 1.0);
        QCOMPARE(zones[1].find("hits")->toNumber(), 0.0);
        // Wilson interval of 0 hits in 30 at 95 %: [0, z^2/(n+z^2)] = [0, 0.1135].
        QVERIFY(std::abs(zones[1].find("ci_high")->toNumber() - 0.1135) < 0.001);
        QCOMPARE(zones[1].find("ci_low")->toNumber(), 0.0);
        QCOMPARE(safety->find("outside_recovery_area")->find("hits")->toNumber(), 0.0);
    }
    void badPolygonIsUsageError()
    {
        QTemporaryDir dir;
        const QString summary = dir.filePath("s.json");
        const Run r = cli({"run", kInput, "--runs", "5", "--quiet", "--summary", summary, "--keep-out", "1,2;3"});
        QCOMPARE(r.code, 2);
        QVERIFY(r.err.contains("--keep-out"));
        QVERIFY(!QFile::exists(summary));
    }
};

QTEST_GUILESS_MAIN(TestCliSafety)
#include "test_cli_safety.moc"
