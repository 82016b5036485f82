// The installed tree: `cmake --install` of this build into a scratch prefix
// gives the programs, the desktop integration, the examples and the motor
// database, and the installed rocketsim-cli, run from another directory with
// no environment overrides, flies an installed example and uses the
// installed data (not the source tree's, which stays in place: removing the
// installed copy must change what it does).
#include <QtTest>

#include <QDir>
#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QStandardPaths>
#include <QTemporaryDir>

namespace {

struct Run {
    int exitCode = -1;
    QByteArray out, err;
};

// Runs `program args` in `cwd` without the variables that redirect the data
// directories, so that only the installed layout can be used.
Run run(const QString& program, const QStringList& args, const QString& cwd)
{
    QProcess p;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    for (const char* v : {"ROCKETSIM_RESOURCES_DIR", "ROCKETSIM_MOTOR_DIR", "ROCKETSIM_RESOURCES"})
        env.remove(QString::fromLatin1(v));
    p.setProcessEnvironment(env);
    p.setWorkingDirectory(cwd);
    p.start(program, args);
    Run r;
    if (!p.waitForFinished(600000)) {
        p.kill();
        p.waitForFinished();
        r.err = "timed out";
        return r;
    }
    r.exitCode = p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1;
    r.out = p.readAllStandardOutput();
    r.err = p.readAllStandardError();
    return r;
}

QJsonObject readJson(const QString& path)
{
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly))
        return {};
    return QJsonDocument::fromJson(f.readAll()).object();
}

} // namespace

class TestInstall : public QObject {
    Q_OBJECT

    QTemporaryDir mRoot; // outside the build directory (the system's temporary directory)
    QString mPrefix, mElsewhere, mCli;

private slots:
    void initTestCase()
    {
        QVERIFY(mRoot.isValid());
        mPrefix = mRoot.filePath("prefix");
        mElsewhere = mRoot.filePath("elsewhere");
        QVERIFY(QDir().mkpath(mElsewhere));
        const Run r = run(QStringLiteral(ROCKETSIM_CMAKE_COMMAND),
            {"--install", QStringLiteral(ROCKETSIM_BINARY_DIR), "--prefix", mPrefix}, mElsewhere);
        QVERIFY2(r.exitCode == 0, r.err.constData());
        mCli = mPrefix + "/bin/rocketsim-cli";
    }

    void treeHasProgramsDataAndDesktopFiles()
    {
        QVERIFY(QFileInfo(mCli).isExecutable());
#ifdef ROCKETSIM_HAVE_GUI
        QVERIFY(QFileInfo(mPrefix + "/bin/rocketsim").isExecutable());
        QVERIFY(QFile::exists(mPrefix + "/share/rocketsim/translations/rocketsim_de.qm"));
        QVERIFY(QFile::exists(mPrefix + "/share/rocketsim/translations/rocketsim_fr.qm"));
#endif
        const auto count = [](const QString& dir, const QString& pattern) {
            return QDir(dir).entryList({pattern}, QDir::Files).size();
        };
        QCOMPARE(count(mPrefix + "/share/applications", "*.desktop"), 1);
        QCOMPARE(count(mPrefix + "/share/mime/packages", "*.xml"), 1);
        QCOMPARE(count(mPrefix + "/share/metainfo", "*.metainfo.xml"), 1);
        QCOMPARE(count(mPrefix + "/share/icons/hicolor/scalable/apps", "*.svg"), 1);
        for (const char* size : {"16x16", "32x32", "48x48", "64x64", "128x128", "256x256"})
            QVERIFY2(count(mPrefix + "/share/icons/hicolor/" + size + "/apps", "*.png") == 1, size);
        // every bundled example and motor file, and the documentation
        const QString res = QStringLiteral(ROCKETSIM_RESOURCES_DIR);
        for (const char* sub : {"examples", "motors", "study"}) {
            const QStringList src = QDir(res + "/" + sub).entryList(QDir::Files);
            QVERIFY(!src.isEmpty());
            QCOMPARE(QDir(mPrefix + "/share/rocketsim/" + sub).entryList(QDir::Files), src);
        }
        QVERIFY(QFile::exists(mPrefix + "/share/doc/rocketsim/README.md"));
        QVERIFY(QFile::exists(mPrefix + "/share/doc/rocketsim/cli.md"));
        QVERIFY(QFile::exists(mPrefix + "/share/doc/rocketsim/user-guide.md"));
    }

    void desktopEntryNamesTheProgramIconAndTypes()
    {
        QFile f(QDir(mPrefix + "/share/applications").entryInfoList({"*.desktop"}).value(0).filePath());
        QVERIFY(f.open(QIODevice::ReadOnly));
        const QByteArray text = f.readAll();
        QVERIFY(text.contains("\nExec=rocketsim %f\n"));
        const QString appId = QFileInfo(f).completeBaseName();
        QVERIFY(text.contains("\nIcon=" + appId.toUtf8() + "\n"));
        QVERIFY(QFile::exists(mPrefix + "/share/icons/hicolor/scalable/apps/" + appId + ".svg"));
        for (const char* type : {"application/x-rocketsim-design", "application/x-openrocket", "application/x-rocksim",
                 "application/x-rasaero"})
            QVERIFY2(text.contains(type), type);
        QFile mime(mPrefix + "/share/mime/packages/rocketsim.xml");
        QVERIFY(mime.open(QIODevice::ReadOnly));
        const QByteArray m = mime.readAll();
        for (const char* glob : {"*.rsim", "*.ork", "*.rkt", "*.cdx1"})
            QVERIFY2(m.contains(QByteArray("<glob pattern=\"") + glob + "\"/>"), glob);
    }

    void desktopFilesValidate()
    {
        // The freedesktop tools (Debian: appstream, desktop-file-utils,
        // shared-mime-info), which scripts/setup.sh installs: a missing one
        // is a broken set-up, not a reason to skip.
        const QString appstream = QStandardPaths::findExecutable("appstreamcli");
        const QString desktop = QStandardPaths::findExecutable("desktop-file-validate");
        const QString mime = QStandardPaths::findExecutable("update-mime-database");
        QVERIFY2(!appstream.isEmpty() && !desktop.isEmpty() && !mime.isEmpty(),
            "appstreamcli, desktop-file-validate and update-mime-database are needed (scripts/setup.sh)");
        { // the metainfo
            const QString meta =
                QDir(mPrefix + "/share/metainfo").entryInfoList({"*.metainfo.xml"}).value(0).filePath();
            const Run r = run(appstream, {"validate", "--no-net", meta}, mElsewhere);
            QVERIFY2(r.exitCode == 0, (r.out + r.err).constData());
            QFile f(meta);
            QVERIFY(f.open(QIODevice::ReadOnly));
            QVERIFY(f.readAll().contains("<release version=\"" ROCKETSIM_PROJECT_VERSION "\""));
        }
        { // the desktop entry
            const QString entry =
                QDir(mPrefix + "/share/applications").entryInfoList({"*.desktop"}).value(0).filePath();
            const Run r = run(desktop, {entry}, mElsewhere);
            QVERIFY2(r.exitCode == 0 && r.out.trimmed().isEmpty(), (r.out + r.err).constData());
        }
        { // the MIME package
            // Compile the installed package into a scratch database: each
            // type with its pattern in the generated glob list.
            const QString db = mRoot.filePath("mime");
            QVERIFY(QDir().mkpath(db + "/packages"));
            QVERIFY(QFile::copy(mPrefix + "/share/mime/packages/rocketsim.xml", db + "/packages/rocketsim.xml"));
            const Run r = run(mime, {db}, mElsewhere);
            QVERIFY2(r.exitCode == 0 && !r.err.contains("rocketsim.xml"), r.err.constData());
            QFile globs(db + "/globs2");
            QVERIFY(globs.open(QIODevice::ReadOnly));
            const QByteArray g = globs.readAll();
            for (const char* line : {"application/x-rocketsim-design:*.rsim", "application/x-openrocket:*.ork",
                     "application/x-rocksim:*.rkt", "application/x-rasaero:*.cdx1"})
                QVERIFY2(g.contains(line), line);
        }
    }

    void installedCliPrintsTheProjectVersion()
    {
        const Run r = run(mCli, {"--version"}, mElsewhere);
        QCOMPARE(r.exitCode, 0);
        QCOMPARE(r.out.trimmed(), QByteArray("rocketsim-cli " ROCKETSIM_PROJECT_VERSION));
    }

    void installedCliFliesAnInstalledExample()
    {
        // The same design through the build tree's program is the reference.
        const QString example = mPrefix + "/share/rocketsim/examples/example.rsim";
        const Run built = run(QStringLiteral(ROCKETSIM_CLI), {"run", example, "--summary", "built.json"}, mElsewhere);
        QVERIFY2(built.exitCode == 0, built.err.constData());
        const Run inst = run(mCli, {"run", example, "--summary", "installed.json"}, mElsewhere);
        QVERIFY2(inst.exitCode == 0, inst.err.constData());
        const QJsonObject a = readJson(mElsewhere + "/built.json").value("nominal").toObject();
        const QJsonObject b = readJson(mElsewhere + "/installed.json").value("nominal").toObject();
        QCOMPARE(b.value("status").toString(), QStringLiteral("ok"));
        QVERIFY(b.value("apogee_m").toDouble() > 1000.0); // a K motor's flight, not a pad failure
        QCOMPARE(b.value("apogee_m").toDouble(), a.value("apogee_m").toDouble());
    }

    void installedCliUsesTheInstalledMotorDatabase()
    {
        // OpenRocket designs name their motors; the database supplies the
        // curve. With the installed motors the Estes C6 flies; without them
        // it is reported missing although the source tree still has it.
        const QString ork = QStringLiteral(ROCKETSIM_TEST_DATA_DIR "/openrocket/A_simple_model_rocket.ork");
        const Run with = run(mCli, {"run", ork, "--simulation", "4", "--summary", "with.json"}, mElsewhere);
        QVERIFY2(with.exitCode == 0, with.err.constData());
        const auto fileText = [this](const char* name) {
            QFile f(mElsewhere + "/" + name);
            return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
        };
        QVERIFY(!(with.out + with.err + fileText("with.json")).contains("has no motor curve"));
        QVERIFY(readJson(mElsewhere + "/with.json").value("nominal").toObject().value("apogee_m").toDouble() > 50.0);

        QVERIFY(QDir(mPrefix + "/share/rocketsim/motors").removeRecursively());
        const Run without = run(mCli, {"run", ork, "--simulation", "4", "--summary", "without.json"}, mElsewhere);
        QVERIFY((without.out + without.err + fileText("without.json")).contains("has no motor curve (Estes C6)"));
    }
};

QTEST_GUILESS_MAIN(TestInstall)
#include "test_install.moc"
