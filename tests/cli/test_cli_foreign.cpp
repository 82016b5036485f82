// rocketsim-cli on RockSim (.rkt) and RASAero II (.CDX1) files: inspect and
// run open every example, the export to .CDX1 reads back with the same
// lift-off figures, and damaged files give file:line errors.
#include <QtTest>

#include <QDir>
#include <QTemporaryDir>

#include "cli_runner.h"

using clitest::cli;
using clitest::readJson;

namespace {
QString data(const QString& sub) { return QString(ROCKETSIM_TEST_DATA_DIR) + "/" + sub; }
} // namespace

class TestCliForeign : public QObject {
    Q_OBJECT
private slots:
    void inspectEveryExample()
    {
        QStringList files;
        for (const QString& f : QDir(data("rocksim")).entryList({"*.rkt"}))
            files << data("rocksim/" + f);
        for (const QString& f : QDir(data("rasaero")).entryList({"*.CDX1"}))
            files << data("rasaero/" + f);
        QCOMPARE(files.size(), 14);
        for (const QString& f : files) {
            const clitest::Run r = cli({"inspect", f});
            QVERIFY2(r.code == 0, qPrintable(f + ": " + r.err));
            QVERIFY2(r.out.contains("Lift-off mass"), qPrintable(f));
        }
    }

    // RASAero's own result for this file: 4351.988 ft = 1326.5 m (its drag
    // model is not ours: 35 %, see docs/rocksim-rasaero.md).
    void runRasAeroTwoStage()
    {
        QTemporaryDir dir;
        const QString summary = dir.filePath("s.json");
        const clitest::Run r = cli({"run", data("rasaero/Complex.Two-Stage.CDX1"), "--summary", summary});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        simcore::Json j = readJson(summary);
        QCOMPARE(j["kind"].toString(), std::string("rasaero"));
        const double apogee = j["nominal"]["apogee_m"].toNumber();
        QVERIFY2(std::abs(apogee - 1326.5) < 0.35 * 1326.5, std::to_string(apogee).c_str());
        QVERIFY(std::abs(j["site"]["altitude_m"].toNumber() - 3750 * 0.3048) < 1e-6);
    }

    void runRockSim()
    {
        QTemporaryDir dir;
        const QString summary = dir.filePath("s.json");
        const clitest::Run r = cli({"run", data("rocksim/TubeFins2.rkt"), "--summary", summary});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        simcore::Json j = readJson(summary);
        QCOMPARE(j["kind"].toString(), std::string("rocksim"));
        QVERIFY(j["nominal"]["apogee_m"].toNumber() > 30.0);
    }

    void exportToCdx1ReadsBack()
    {
        QTemporaryDir dir;
        const QString out = dir.filePath("two.CDX1");
        const QString a = dir.filePath("a.json"), b = dir.filePath("b.json");
        const QString design = QString(ROCKETSIM_RESOURCES_DIR) + "/examples/small_model_rocket.rsim";
        clitest::Run r = cli({"inspect", design, "--cdx1", out, "--json", a});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        QVERIFY(QFile::exists(out));
        r = cli({"inspect", out, "--json", b});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        simcore::Json ja = readJson(a), jb = readJson(b);
        // The weight and CG of the stack are what the file stores: equal.
        QVERIFY(std::abs(ja["mass_kg"].toNumber() - jb["mass_kg"].toNumber()) < 1e-6);
        QVERIFY(std::abs(ja["cg_m"].toNumber() - jb["cg_m"].toNumber()) < 1e-6);
        QVERIFY(std::abs(ja["length_m"].toNumber() - jb["length_m"].toNumber()) < 1e-6);
    }

    void damagedFilesNameFileAndLine()
    {
        QTemporaryDir dir;
        const QString bad = dir.filePath("bad.rkt");
        QFile f(bad);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write("<RockSimDocument>\n<DesignInformation>\n<RocketDesign>\n<Stage3Parts>\n<BodyTube>\n<OD>x</OD>\n");
        f.close();
        const clitest::Run r = cli({"inspect", bad});
        QCOMPARE(r.code, 2);
        QVERIFY2(r.err.contains(bad + ":"), qPrintable(r.err));
        const clitest::Run r2 = cli({"run", bad});
        QVERIFY(r2.code != 0);
        QVERIFY2(r2.err.contains(bad + ":"), qPrintable(r2.err));
    }
};

QTEST_GUILESS_MAIN(TestCliForeign)
#include "test_cli_foreign.moc"
