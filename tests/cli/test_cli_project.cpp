// The command line on the designer's Project: 'run' flies what openInput
// opens (an OpenRocket file's default case by the documented rule), the
// project's ensemble runs and seed (--ensemble, --runs/--seed override),
// reports the site's latitude/longitude, and its summary is the one
// designer::runSummary builds for the desktop program, byte for byte.
#include <QtTest>

#include <fstream>

#include "cli_runner.h"
#include "designer/formats/open_input.h"
#include "designer/results/run_summary.h"

using clitest::cli;
using clitest::readJson;

namespace {

QString example(const char* name) { return QStringLiteral(ROCKETSIM_RESOURCES_DIR "/examples/") + name; }
QString data(const char* rel) { return QStringLiteral(ROCKETSIM_TEST_DATA_DIR "/") + rel; }

/// `text` without the lines of the machine-dependent keys.
std::string stable(const std::string& text)
{
    std::string out;
    std::istringstream in(text);
    std::string line;
    static const QRegularExpression volatileKey(QStringLiteral("^\\s*\"(threads|wall_s|runs_per_s)\"\\s*:"));
    while (std::getline(in, line))
        if (!volatileKey.match(QString::fromStdString(line)).hasMatch())
            out += line + "\n";
    return out;
}

double num(const simcore::Json& j, std::initializer_list<const char*> path)
{
    const simcore::Json* p = &j;
    for (const char* k : path) {
        p = p->find(k);
        if (!p)
            return std::nan("");
    }
    return p->isNumber() ? p->toNumber() : std::nan("");
}

} // namespace

class TestCliProject : public QObject {
    Q_OBJECT
private slots:
    void librarySummaryIsTheCommandLines_data()
    {
        QTest::addColumn<QString>("input");
        QTest::addColumn<long>("runs");
        for (long runs : {1L, 16L}) {
            const QByteArray tag = runs == 1 ? "nominal" : "ensemble";
            QTest::newRow("design " + tag) << example("example.rsim") << runs;
            QTest::newRow("ork " + tag) << data("openrocket/Dual_parachute_deployment.ork") << runs;
            QTest::newRow("crs " + tag) << data("crs/SimulationInput.xml") << runs;
        }
    }
    void librarySummaryIsTheCommandLines()
    {
        QFETCH(QString, input);
        QFETCH(long, runs);
        QTemporaryDir dir;
        const QString out = dir.filePath("summary.json");
        const clitest::Run r =
            cli({"run", input, "--runs", QString::number(runs), "--seed", "7", "--summary", out, "--quiet"});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        const std::string fromCli = clitest::readAll(out);

        designer::RunOptions o;
        o.runs = runs;
        o.seed = 7;
        const std::string fromLib =
            designer::summaryText(designer::runSummary(designer::openInput(input.toStdString()), o));
        if (runs == 1)
            QCOMPARE(fromLib, fromCli); // every byte
        else
            QCOMPARE(stable(fromLib), stable(fromCli)); // all but threads, wall_s, runs_per_s
        QVERIFY(fromCli.find("\"nominal\"") != std::string::npos);
    }

    void ensembleSettingsOfTheProject()
    {
        QTemporaryDir dir;
        std::string text = clitest::readAll(example("small_model_rocket.rsim"));
        const auto end = text.find("</RocketSimDesign>");
        QVERIFY(end != std::string::npos);
        text.insert(end, "  <Ensemble runs=\"12\" seed=\"99\"/>\n");
        const QString design = dir.filePath("ensemble.rsim");
        {
            std::ofstream f(design.toStdString(), std::ios::binary);
            f << text;
        }
        const QString s = dir.filePath("s.json");
        auto runAndRead = [&](QStringList extra) {
            QStringList args = {"run", design, "--summary", s, "--quiet"};
            args << extra;
            const clitest::Run r = cli(args);
            if (r.code != 0)
                qWarning("%s", qPrintable(r.err));
            return readJson(s);
        };
        simcore::Json j = runAndRead({"--ensemble"});
        QCOMPARE(num(j, {"runs"}), 12.0);
        QCOMPARE(num(j, {"seed"}), 99.0);
        QCOMPARE(num(j, {"completed"}), 12.0);
        j = runAndRead({"--ensemble", "--runs", "5", "--seed", "3"});
        QCOMPARE(num(j, {"runs"}), 5.0);
        QCOMPARE(num(j, {"seed"}), 3.0);
        j = runAndRead({"--runs", "4"}); // the project's seed without --seed
        QCOMPARE(num(j, {"runs"}), 4.0);
        QCOMPARE(num(j, {"seed"}), 99.0);
        j = runAndRead({}); // without --ensemble or --runs: the nominal flight
        QCOMPARE(num(j, {"runs"}), 1.0);
        QVERIFY(!j.find("seed"));
    }

    void orkDefaultCaseAndSitePosition()
    {
        // Issue 12: the desktop program flew this file's default motor
        // configuration (H999N) on the first stored simulation's 3.048 m
        // rod in its 2 m/s easterly: rail exit 62.6 m/s, landing 124.5 m
        // west. 'run' without --simulation now flies the same problem (it
        // flew a 1 m rod in still air, 35.7 m/s, landing at the pad).
        QTemporaryDir dir;
        const QString s = dir.filePath("s.json");
        const clitest::Run r =
            cli({"run", data("openrocket/Dual_parachute_deployment.ork"), "--summary", s, "--quiet"});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        const simcore::Json j = readJson(s);
        QVERIFY2(std::abs(num(j, {"nominal", "rail_exit_speed_mps"}) - 62.6) < 0.1,
            qPrintable(QString::number(num(j, {"nominal", "rail_exit_speed_mps"}))));
        QVERIFY2(std::abs(num(j, {"nominal", "landing_east_m"}) + 124.5) < 0.5,
            qPrintable(QString::number(num(j, {"nominal", "landing_east_m"}))));
        QCOMPARE(num(j, {"site_lat_deg"}), 28.61);
        QCOMPARE(num(j, {"site_lon_deg"}), -80.6);
        // a design without a position has none in its summary
        const clitest::Run d = cli({"run", example("small_model_rocket.rsim"), "--summary", s, "--quiet"});
        QCOMPARE(d.code, 0);
        QVERIFY(!readJson(s).find("site_lat_deg"));
    }
};

QTEST_GUILESS_MAIN(TestCliProject)
#include "test_cli_project.moc"
