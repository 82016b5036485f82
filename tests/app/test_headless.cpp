// The desktop program without a display (issue 12 item 6), run as a user
// or a CI script runs it: --help and --version with no display at all,
// --save-as through the document, and --run ... --export-summary, whose
// figures must equal rocketsim-cli's summary of the same file exactly.
#include <QtTest>

#include <QProcess>
#include <QTemporaryDir>

#include "simcore/core/json.h"

namespace {

struct Result {
    int exitCode = -1;
    QString out, err;
};

/// Run `program` with `args` in an environment without a display (no
/// DISPLAY, no WAYLAND_DISPLAY, no QT_QPA_PLATFORM unless `platform` is
/// given) and a settings directory of its own.
Result runProgram(
    const QString& program, const QStringList& args, const QString& configDir, const QString& platform = {})
{
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.remove("DISPLAY");
    env.remove("WAYLAND_DISPLAY");
    env.remove("QT_QPA_PLATFORM");
    if (!platform.isEmpty())
        env.insert("QT_QPA_PLATFORM", platform);
    env.insert("XDG_CONFIG_HOME", configDir);
    env.insert("XDG_DATA_HOME", configDir);
    QProcess p;
    p.setProcessEnvironment(env);
    p.start(program, args);
    Result r;
    if (!p.waitForFinished(10 * 60 * 1000)) {
        p.kill();
        p.waitForFinished();
        r.err = QStringLiteral("timed out");
        return r;
    }
    r.exitCode = p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1;
    r.out = QString::fromUtf8(p.readAllStandardOutput());
    r.err = QString::fromUtf8(p.readAllStandardError());
    return r;
}

simcore::Json readJson(const QString& path)
{
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly))
        return simcore::Json();
    return simcore::Json::parse(f.readAll().toStdString());
}

} // namespace

class TestHeadless : public QObject {
    Q_OBJECT

    QTemporaryDir mDir;

    QString gui() const { return QStringLiteral(ROCKETSIM_GUI); }
    QString cli() const { return QStringLiteral(ROCKETSIM_CLI); }

    /// The GUI's and the CLI's summaries of `input`: nominal (runs == 1) or
    /// an ensemble of `runs` runs with `seed`.
    void bothSummaries(const QString& input, int runs, int seed, simcore::Json* gj, simcore::Json* cj)
    {
        const QString tag = QFileInfo(input).completeBaseName() + QString::number(runs);
        const QString g = mDir.filePath(tag + "-gui.json"), c = mDir.filePath(tag + "-cli.json");
        QStringList gArgs{"--export-summary", g};
        QStringList cArgs{"run", input, "--summary", c, "--quiet", "--runs", QString::number(runs)};
        if (runs == 1)
            gArgs << "--run"
                  << "nominal";
        else {
            gArgs << "--run"
                  << "ensemble"
                  << "--runs" << QString::number(runs) << "--seed" << QString::number(seed);
            cArgs << "--seed" << QString::number(seed);
        }
        gArgs << input;
        const Result rg = runProgram(gui(), gArgs, mDir.path());
        QVERIFY2(rg.exitCode == 0, qPrintable(rg.err));
        const Result rc = runProgram(cli(), cArgs, mDir.path());
        QVERIFY2(rc.exitCode == 0, qPrintable(rc.err));
        *gj = readJson(g);
        *cj = readJson(c);
        QVERIFY(gj->isObject());
        QVERIFY(cj->isObject());
    }

    /// `key` of both summaries, compared as JSON text (exact numbers).
    static void sameKey(const simcore::Json& g, const simcore::Json& c, const char* key)
    {
        const simcore::Json* a = g.find(key);
        const simcore::Json* b = c.find(key);
        QVERIFY2(b, key);
        QVERIFY2(a, qPrintable(QStringLiteral("the desktop program's summary has no '%1'").arg(key)));
        QCOMPARE(QString::fromStdString(a->dump(1)), QString::fromStdString(b->dump(1)));
    }

private slots:
    void initTestCase() { QVERIFY(mDir.isValid()); }

    void helpAndVersionNeedNoDisplay()
    {
        const Result v = runProgram(gui(), {"--version"}, mDir.path());
        QVERIFY2(v.exitCode == 0, qPrintable(v.err));
        QVERIFY2(v.out.contains("rocketsim 0.1.0"), qPrintable(v.out));
        const Result h = runProgram(gui(), {"--help"}, mDir.path());
        QVERIFY2(h.exitCode == 0, qPrintable(h.err));
        for (const char* o : {"--save-as", "--export-summary", "--run", "--runs", "--seed"})
            QVERIFY2(h.out.contains(QLatin1String(o)), o);
    }

    void usageErrors()
    {
        const QString in = QStringLiteral(ROCKETSIM_RESOURCES_DIR "/examples/example.rsim");
        // --export-summary without --run, and a run count of 0: exit 2, a reason.
        Result r = runProgram(gui(), {"--export-summary", mDir.filePath("x.json"), in}, mDir.path());
        QCOMPARE(r.exitCode, 2);
        QVERIFY(r.err.contains("--run"));
        r = runProgram(
            gui(), {"--export-summary", mDir.filePath("x.json"), "--run", "ensemble", "--runs", "0", in}, mDir.path());
        QCOMPARE(r.exitCode, 2);
        QVERIFY(r.err.contains("--runs"));
        QVERIFY(!QFile::exists(mDir.filePath("x.json")));
        // A file that does not exist: exit 2, named.
        r = runProgram(gui(), {"--save-as", mDir.filePath("y.rsim"), mDir.filePath("missing.rsim")}, mDir.path());
        QCOMPARE(r.exitCode, 2);
        QVERIFY(r.err.contains("missing.rsim"));
        QVERIFY(!QFile::exists(mDir.filePath("y.rsim")));
    }

    void saveAsWritesTheDesign()
    {
        const QString in = QStringLiteral(ROCKETSIM_RESOURCES_DIR "/examples/example.rsim");
        const QString out = mDir.filePath("saved.rsim");
        const Result r = runProgram(gui(), {"--save-as", out, in}, mDir.path(), "offscreen");
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        QVERIFY(QFile::exists(out));
        // The saved file flies as the original: the command line's nominal
        // summary of both is the same.
        const QString a = mDir.filePath("a.json"), b = mDir.filePath("b.json");
        QCOMPARE(runProgram(cli(), {"run", in, "--runs", "1", "--quiet", "--summary", a}, mDir.path()).exitCode, 0);
        QCOMPARE(runProgram(cli(), {"run", out, "--runs", "1", "--quiet", "--summary", b}, mDir.path()).exitCode, 0);
        sameKey(readJson(a), readJson(b), "nominal");
    }

    void summaryEqualsTheCommandLines_data()
    {
        QTest::addColumn<QString>("input");
        QTest::newRow("rsim") << QStringLiteral(ROCKETSIM_RESOURCES_DIR "/examples/example.rsim");
        QTest::newRow("ork") << QStringLiteral(ROCKETSIM_TEST_DATA_DIR "/openrocket/Dual_parachute_deployment.ork");
        QTest::newRow("crs") << QStringLiteral(ROCKETSIM_TEST_DATA_DIR "/crs/SimulationInput.xml");
    }
    void summaryEqualsTheCommandLines()
    {
        QFETCH(QString, input);
        simcore::Json g, c;
        bothSummaries(input, 1, 0, &g, &c);
        if (QTest::currentTestFailed())
            return;
        for (const char* key : {"nominal", "mass_flow", "runs", "site", "warnings"})
            sameKey(g, c, key);

        // A seeded ensemble: every statistic the same, to the last digit.
        bothSummaries(input, 24, 7, &g, &c);
        if (QTest::currentTestFailed())
            return;
        for (const char* key : {"nominal", "runs", "seed", "mass_flow", "completed", "failed_count", "cancelled",
                 "ensemble", "landing_ellipse", "failed", "sensitivity", "site"})
            sameKey(g, c, key);
        QCOMPARE(g.find("completed")->toNumber(), 24.0);
    }
};

QTEST_GUILESS_MAIN(TestHeadless)

#include "test_headless.moc"
