// 'rocketsim-cli run INPUT --runs N': the Monte Carlo branch end to end on
// the sample rocket: the JSON summary's keys and values, reproducibility
// across thread counts, the streamed CSV / XML, the uncertainty file.
#include <QtTest>

#include "cli_runner.h"

#include <QFileInfo>

#include <set>

#include "simcore/formats/csv.h"
#include "simcore/core/json.h"
#include "simcore/formats/output_xml.h"

using namespace simcore;
using namespace clitest;

namespace {

const QString kSample = QStringLiteral(ROCKETSIM_TEST_DATA_DIR "/crs/SimulationInput.xml");

double num(const Json& j, std::initializer_list<const char*> path)
{
    const Json* p = &j;
    for (const char* k : path) {
        p = p->find(k);
        if (!p)
            return std::nan("");
    }
    return p->isNumber() ? p->toNumber() : std::nan("");
}

} // namespace

class TestCliEnsemble : public QObject {
    Q_OBJECT
private:
    QTemporaryDir mDir;

private slots:
    void summaryKeysAndValues()
    {
        const QString json = mDir.filePath("mc.json");
        const Run r =
            cli({"run", kSample, "--runs", "24", "--seed", "11", "--threads", "2", "--summary", json, "--quiet"});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        const Json j = readJson(json);
        QCOMPARE(num(j, {"runs"}), 24.0);
        QCOMPARE(num(j, {"seed"}), 11.0);
        QCOMPARE(num(j, {"completed"}), 24.0);
        QVERIFY(j.find("cancelled") && !j.find("cancelled")->toBool());
        QVERIFY(j.find("failed") && j.find("failed")->isArray());
        const double nomApogee = num(j, {"nominal", "apogee_m"});
        // The original system flew this input's nominal to 2613.04 m (its
        // SimulationOutput sample); this core is 0.3 % lower (2604.6 m; the
        // original's RKF45 error control, docs/physics.md), within 1 %.
        QVERIFY2(std::fabs(nomApogee - 2613.04) < 0.01 * 2613.04, qPrintable(QString::number(nomApogee)));
        for (const char* q : {"apogee_m", "landing_east_m", "landing_north_m", "landing_time_s"}) {
            const double mean = num(j, {"ensemble", q, "mean"}), sd = num(j, {"ensemble", q, "std"});
            const double p05 = num(j, {"ensemble", q, "p05"}), p95 = num(j, {"ensemble", q, "p95"});
            QVERIFY2(std::isfinite(mean) && std::isfinite(sd) && sd > 0.0, q);
            QVERIFY2(p05 <= mean && mean <= p95, q);
        }
        // The draws are symmetric about the nominal inputs, so the mean apogee
        // is the nominal one up to second-order terms: 2000 runs (seed 11)
        // gave 2604.1 +- 7.4 m against 2604.6 m. 24 runs' mean then lies
        // within three standard errors sd / sqrt(24) (about 150 m).
        const double sdApogee = num(j, {"ensemble", "apogee_m", "std"});
        QVERIFY2(std::fabs(num(j, {"ensemble", "apogee_m", "mean"}) - nomApogee) < 3 * sdApogee / std::sqrt(24.0),
            qPrintable(QString("%1 +- %2").arg(num(j, {"ensemble", "apogee_m", "mean"})).arg(sdApogee)));
        const double a1 = num(j, {"landing_ellipse", "sigma1", "semi_major_m"});
        const double a3 = num(j, {"landing_ellipse", "sigma3", "semi_major_m"});
        QVERIFY(a1 > 0.0 && std::fabs(a3 - 3 * a1) < 1e-6 * a3);
        QVERIFY(num(j, {"landing_ellipse", "sigma1", "semi_minor_m"}) <= a1);
        QVERIFY(std::isfinite(num(j, {"landing_ellipse", "angle_deg"})));
    }

    void sameResultForAnyThreadCount()
    {
        QString dumps[2];
        int i = 0;
        for (const char* t : {"1", "3"}) {
            const QString json = mDir.filePath(QString("t%1.json").arg(t));
            const Run r =
                cli({"run", kSample, "--runs", "12", "--seed", "5", "--threads", t, "--summary", json, "--quiet"});
            QVERIFY2(r.code == 0, qPrintable(r.err));
            const Json j = readJson(json);
            dumps[i++] = QString::fromStdString(j.find("ensemble")->dump(-1) + j.find("landing_ellipse")->dump(-1));
        }
        QCOMPARE(dumps[0], dumps[1]);
    }

    void nominalIsTheSingleRun()
    {
        const QString one = mDir.filePath("one.json"), many = mDir.filePath("many.json");
        QCOMPARE(cli({"run", kSample, "--runs", "1", "--summary", one}).code, 0);
        QCOMPARE(cli({"run", kSample, "--runs", "4", "--summary", many, "--quiet"}).code, 0);
        QCOMPARE(num(readJson(one), {"nominal", "apogee_m"}), num(readJson(many), {"nominal", "apogee_m"}));
        QCOMPARE(num(readJson(one), {"nominal", "landing_time_s"}), num(readJson(many), {"nominal", "landing_time_s"}));
    }

    void streamedCsvAndXml()
    {
        const QString csv = mDir.filePath("mc.csv"), xml = mDir.filePath("mc.xml"), json = mDir.filePath("s.json");
        const Run r = cli(
            {"run", kSample, "--runs", "10", "--seed", "3", "--csv", csv, "--xml", xml, "--summary", json, "--quiet"});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        const TrackSet ts = readTrajectoryCsv(csv.toStdString());
        std::vector<int> runs;
        for (const Track& t : ts.tracks)
            runs.push_back(t.run);
        QCOMPARE(runs, (std::vector<int>{0, 1, 2, 3, 4, 5, 6, 7, 8, 9})); // in run order
        const SimulationOutput out = readSimulationOutput(xml.toStdString());
        QCOMPARE(out.runs.size(), std::size_t(10));
        QCOMPARE(out.runs.front().number, 1);
        // The CSV's nominal track ends where the summary says it lands.
        const Json j = readJson(json);
        QVERIFY(std::fabs(ts.tracks.front().points.back().east - num(j, {"nominal", "landing_east_m"})) < 1.0);
        // Without --csv / --xml nothing per-step is written.
        const QString json2 = mDir.filePath("only.json");
        QCOMPARE(cli({"run", kSample, "--runs", "3", "--summary", json2, "--quiet"}).code, 0);
        QVERIFY(!QFile::exists(mDir.filePath("only.csv")));
    }

    void terminateKeepsFinishedRuns()
    {
        // SIGTERM (or Ctrl-C) stops the ensemble; the finished runs are
        // summarised and the CSV holds exactly them.
        const QString json = mDir.filePath("cancel.json"), csv = mDir.filePath("cancel.csv");
        QProcess p;
        p.start(QStringLiteral(ROCKETSIM_CLI),
            {"run", kSample, "--runs", "200000", "--threads", "2", "--summary", json, "--csv", csv, "--quiet"});
        QVERIFY(p.waitForStarted());
        // Wait until at least one run is in the CSV's temporary (it is
        // written run by run, a run's rows at once; a run of the sample is
        // some 100 kB), then stop it. A bounded wait on that state, not a
        // sleep: on a loaded machine it just takes longer.
        const QString tmp = csv + ".tmp-" + QString::number(p.processId());
        QTRY_VERIFY_WITH_TIMEOUT(QFileInfo(tmp).size() > 200000, 300000);
        p.terminate();
        QVERIFY(p.waitForFinished(120000));
        QCOMPARE(p.exitStatus(), QProcess::NormalExit);
        QCOMPARE(p.exitCode(), 1);
        const Json j = readJson(json);
        QVERIFY(j.find("cancelled") && j.find("cancelled")->toBool());
        const double done = num(j, {"completed"});
        QVERIFY2(done >= 1 && done < 200000, qPrintable(QString::number(done)));
        const TrackSet ts = readTrajectoryCsv(csv.toStdString());
        QCOMPARE(double(ts.tracks.size()), done);
        QVERIFY(!ts.tracks.empty());
        QCOMPARE(ts.tracks.front().run, 0);
    }

    void failedRunsAreListedNotFatal()
    {
        // The nominal lands after 667.7 s: with MaxTimeSpan 670 s the runs
        // that descend more slowly fail ("no landing"), the others do not.
        QFile in(kSample);
        QVERIFY(in.open(QIODevice::ReadOnly));
        QByteArray xml = in.readAll();
        QVERIFY(xml.contains("<MaxTimeSpan>2000</MaxTimeSpan>"));
        const QString tight = mDir.filePath("tight.xml"), none = mDir.filePath("none.xml");
        for (const auto& [path, span] : {std::pair{tight, QByteArray("670")}, std::pair{none, QByteArray("100")}}) {
            QFile f(path);
            QVERIFY(f.open(QIODevice::WriteOnly));
            f.write(
                QByteArray(xml).replace("<MaxTimeSpan>2000</MaxTimeSpan>", "<MaxTimeSpan>" + span + "</MaxTimeSpan>"));
        }
        const QString json = mDir.filePath("tight.json");
        Run r = cli({"run", tight, "--runs", "40", "--seed", "9", "--summary", json, "--quiet"});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        Json j = readJson(json);
        const double failed = num(j, {"failed_count"});
        QVERIFY2(failed > 0 && failed < 40, qPrintable(QString::number(failed)));
        QCOMPARE(double(j.find("failed")->toArray().size()), failed);
        for (const Json& f : j.find("failed")->toArray()) {
            QVERIFY(f.find("run")->toNumber() > 0); // the nominal itself lands in time
            QVERIFY(!f.find("reason")->toString().empty());
        }
        QCOMPARE(num(j, {"ensemble", "apogee_m", "count"}), 40.0 - failed);
        // Every run failing is a run-time failure (exit 1), summary still written.
        const QString json2 = mDir.filePath("none.json");
        r = cli({"run", none, "--runs", "6", "--summary", json2, "--quiet"});
        QCOMPARE(r.code, 1);
        j = readJson(json2);
        QCOMPARE(num(j, {"failed_count"}), 6.0);
    }

    void uncertaintyFileAndErrors()
    {
        const QString json = mDir.filePath("u.json");
        const QString u = QStringLiteral(ROCKETSIM_TEST_DATA_DIR "/crs/Uncertainty-no-declination-thrust.xml");
        Run r = cli({"run", kSample, "--runs", "6", "--uncertainty", u, "--summary", json, "--quiet"});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        const Json uj = readJson(json);
        const Json* src = uj.find("uncertainty");
        QVERIFY(src && src->toString() == u.toStdString());

        QFile bad(mDir.filePath("bad_u.xml"));
        QVERIFY(bad.open(QIODevice::WriteOnly));
        bad.write("<Uncertainty>\n<StochasticCoefficients>\n<CD>-1</CD>\n</StochasticCoefficients>\n</Uncertainty>\n");
        bad.close();
        r = cli({"run", kSample, "--runs", "6", "--uncertainty", bad.fileName(), "--quiet"});
        QCOMPARE(r.code, 2);
        QVERIFY2(r.err.contains("bad_u.xml:3") && r.err.contains("<CD>"), qPrintable(r.err));
        r = cli({"run", kSample, "--runs", "6", "--seed", "-4"});
        QCOMPARE(r.code, 2);
        QVERIFY(r.err.contains("--seed"));
    }
};

QTEST_GUILESS_MAIN(TestCliEnsemble)
#include "test_cli_ensemble.moc"
