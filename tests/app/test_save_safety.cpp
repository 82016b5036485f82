// GUI test: no lost work. A desktop program killed (SIGKILL) in the middle
// of a save leaves the previous file byte for byte, and its autosave is
// offered back by the next start; a save onto a full disk (a file-size
// limit stands in for it) or a read-only file system fails with a message
// naming the file, keeps the old file and leaves the document modified.
//
// The killed program is this test binary started again with
// ROCKETSIM_SAVE_CRASH_CHILD set: it opens the design, edits it through the
// launch tab, autosaves, then saves and kills itself after the first chunk
// of the new content has reached the temporary file, before the rename.
#include <QtTest>

#include <QApplication>
#include <QDoubleSpinBox>
#include <QFile>
#include <QProcess>
#include <QScopeGuard>

#include <csignal>
#include <cstdio>
#include <sys/resource.h>
#include <unistd.h>

#include "designer/formats/design_file.h"
#include "document.h"
#include "fileio.h"
#include "launchtab.h"
#include "mainwindow.h"

using namespace app;

namespace {

constexpr double kEditedDeclination = 33.0;

void commonSetup()
{
    QCoreApplication::setOrganizationName("RocketrySimulatorSaveTest");
    QStandardPaths::setTestModeEnabled(true);
}

QByteArray readBytes(const QString& path)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

QString example() { return QStringLiteral(ROCKETSIM_RESOURCES_DIR "/examples/example.rsim"); }

/// A writable copy of the example design at `target`; its bytes.
QByteArray placeExample(const QString& target)
{
    if (!QFile::copy(example(), target))
        return QByteArray();
    QFile::setPermissions(target, QFileDevice::ReadOwner | QFileDevice::WriteOwner);
    return readBytes(target);
}

// The child: edit, autosave, then die during the save of `target`.
int crashChild(const QString& target)
{
    MainWindow w;
    w.setProperty("noDialogs", true);
    QString error;
    if (!w.openFile(target, &error)) {
        std::fprintf(stderr, "child: cannot open %s: %s\n", qPrintable(target), qPrintable(error));
        return 3;
    }
    auto* decl = w.launchTab()->findChild<QDoubleSpinBox*>("railDeclination");
    if (!decl)
        return 4;
    decl->setValue(kEditedDeclination);
    w.autosave();
    setWriteProgressHook([](qint64 written, qint64 total) {
        std::printf("killing during save at byte %lld of %lld\n", static_cast<long long>(written),
            static_cast<long long>(total));
        std::fflush(stdout);
        ::kill(::getpid(), SIGKILL);
    });
    w.saveTo(target, &error);
    std::fprintf(stderr, "child: the save returned (%s)\n", qPrintable(error));
    return 5;
}

void editRail(MainWindow& w, double v)
{
    auto* s = w.launchTab()->findChild<QDoubleSpinBox*>("railLength");
    QVERIFY(s);
    s->setValue(v);
}

} // namespace

class TestSaveSafety : public QObject {
    Q_OBJECT

private slots:
    void initTestCase() { QFile::remove(MainWindow::recoveryPath()); }

    void killDuringSaveKeepsPreviousFileAndRecovers()
    {
        QTemporaryDir dir;
        const QString target = dir.filePath("design.rsim");
        const QByteArray before = placeExample(target);
        QVERIFY(!before.isEmpty());
        const double declBefore = designer::loadDesign(target.toStdString()).site.declinationDeg;
        QVERIFY(declBefore != kEditedDeclination);
        QFile::remove(MainWindow::recoveryPath());

        QProcess child;
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        env.insert("ROCKETSIM_SAVE_CRASH_CHILD", target);
        env.insert("QT_QPA_PLATFORM", "offscreen");
        child.setProcessEnvironment(env);
        child.start(QCoreApplication::applicationFilePath(), {});
        QVERIFY(child.waitForStarted());
        QVERIFY(child.waitForFinished(120000));
        const QString out = QString::fromLocal8Bit(child.readAllStandardOutput());
        const QString err = QString::fromLocal8Bit(child.readAllStandardError());
        // Killed by its signal, and from inside the save.
        QVERIFY2(child.exitStatus() == QProcess::CrashExit, qPrintable(out + err));
        QVERIFY2(out.contains("killing during save at byte"), qPrintable(out + err));

        // The previous file, byte for byte, and still a valid design.
        QCOMPARE(readBytes(target), before);
        QCOMPARE(designer::loadDesign(target.toStdString()).site.declinationDeg, declBefore);

        // The next start offers the autosave back: the edit is there, the
        // document is modified and belongs to the original file.
        QVERIFY(QFile::exists(MainWindow::recoveryPath()));
        MainWindow w;
        w.setProperty("noDialogs", true);
        w.offerRecovery();
        QCOMPARE(w.document()->site().declinationDeg, kEditedDeclination);
        QVERIFY(w.document()->isModified());
        QCOMPARE(w.document()->filePath(), target);
        QVERIFY(!QFile::exists(MainWindow::recoveryPath()));

        // Saving the recovered work now replaces the file.
        QString error;
        QVERIFY2(w.saveTo(target, &error), qPrintable(error));
        QCOMPARE(designer::loadDesign(target.toStdString()).site.declinationDeg, kEditedDeclination);
    }

    void fullDiskKeepsPreviousFileAndModified()
    {
        // RLIMIT_FSIZE makes writes past the limit fail with EFBIG, as a
        // full disk fails them with ENOSPC, for root too.
        QTemporaryDir dir;
        const QString target = dir.filePath("design.rsim");
        const QByteArray before = placeExample(target);
        QVERIFY(!before.isEmpty());
        MainWindow w;
        w.setProperty("noDialogs", true);
        QString error;
        QVERIFY2(w.openFile(target, &error), qPrintable(error));
        editRail(w, 4.25);
        QVERIFY(w.document()->isModified());

        rlimit old{};
        QCOMPARE(::getrlimit(RLIMIT_FSIZE, &old), 0);
        const auto oldHandler = std::signal(SIGXFSZ, SIG_IGN);
        rlimit small = old;
        small.rlim_cur = 1024; // the design is several kB
        QCOMPARE(::setrlimit(RLIMIT_FSIZE, &small), 0);
        const bool saved = w.saveTo(target, &error);
        ::setrlimit(RLIMIT_FSIZE, &old);
        std::signal(SIGXFSZ, oldHandler);

        QVERIFY(!saved);
        QVERIFY2(error.contains("design.rsim"), qPrintable(error));
        QVERIFY(w.document()->isModified());
        QCOMPARE(readBytes(target), before);
        // no temporary left beside it
        QCOMPARE(QDir(dir.path()).entryList(QDir::Files), QStringList{"design.rsim"});
        // with space again the same document saves
        QVERIFY2(w.saveTo(target, &error), qPrintable(error));
        QVERIFY(!w.document()->isModified());
        QCOMPARE(designer::loadDesign(target.toStdString()).site.railLength, 4.25);
    }

    void readOnlyFileSystemKeepsModified()
    {
        // Root writes through permission bits, so a read-only tmpfs mount
        // stands in for a read-only disk where mounting is allowed.
        if (::geteuid() != 0)
            QSKIP("needs root to mount a read-only file system (test_project_files covers permissions)");
        QTemporaryDir dir;
        const QString mnt = dir.filePath("ro");
        QVERIFY(QDir().mkpath(mnt));
        if (QProcess::execute("mount", {"-t", "tmpfs", "-o", "size=1m", "rocketsim-test", mnt}) != 0)
            QSKIP("mount is not permitted here");
        auto unmount = qScopeGuard([&] { QProcess::execute("umount", {mnt}); });
        const QString target = mnt + "/design.rsim";
        QVERIFY(QFile::copy(example(), target));
        const QByteArray before = readBytes(target);
        QCOMPARE(QProcess::execute("mount", {"-o", "remount,ro", mnt}), 0);

        MainWindow w;
        w.setProperty("noDialogs", true);
        QString error;
        QVERIFY2(w.openFile(target, &error), qPrintable(error));
        editRail(w, 5.5);
        QVERIFY(!w.saveTo(target, &error));
        QVERIFY2(error.contains("design.rsim"), qPrintable(error));
        QVERIFY(w.document()->isModified());
        QCOMPARE(readBytes(target), before);
    }
};

int main(int argc, char** argv)
{
    QApplication app(argc, argv);
    commonSetup();
    const QString target = qEnvironmentVariable("ROCKETSIM_SAVE_CRASH_CHILD");
    if (!target.isEmpty())
        return crashChild(target);
    TestSaveSafety t;
    return QTest::qExec(&t, argc, argv);
}

#include "test_save_safety.moc"
