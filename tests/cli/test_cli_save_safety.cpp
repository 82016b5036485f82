// CLI test: no lost output files. rocketsim-cli streams its trajectory CSV
// and output XML into temporaries beside the targets; killed (SIGKILL)
// while they grow, or stopped by a full disk (a file-size limit on the
// child stands in for it), it leaves the previous files byte for byte.
#include <QtTest>

#include <QDir>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QProcess>
#include <QTemporaryDir>

#include <csignal>
#include <sys/resource.h>

#include "cli_runner.h"

namespace {

QString sample() { return QStringLiteral(ROCKETSIM_RESOURCES_DIR "/examples/SimulationInput.xml"); }

void writeBytes(const QString& path, const QByteArray& b)
{
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly));
    QCOMPARE(f.write(b), qint64(b.size()));
}

} // namespace

class TestCliSaveSafety : public QObject {
    Q_OBJECT

private slots:
    void killWhileStreamingKeepsPreviousFiles()
    {
        QTemporaryDir dir;
        const QString csv = dir.filePath("out.csv"), xml = dir.filePath("out.xml");
        const QByteArray oldCsv = "previous csv\n", oldXml = "<previous/>\n";
        writeBytes(csv, oldCsv);
        writeBytes(xml, oldXml);

        QProcess p;
        p.start(QStringLiteral(ROCKETSIM_CLI),
            {"run", sample(), "--runs", "20000", "--threads", "1", "--seed", "5", "--csv", csv, "--xml", xml,
                "--quiet"});
        QVERIFY(p.waitForStarted());
        const QString pid = QString::number(p.processId());
        const QString tmp = csv + ".tmp-" + pid;
        // Kill once the temporary has data in it: the run is mid-write.
        QElapsedTimer t;
        t.start();
        bool caught = false;
        while (p.state() == QProcess::Running && t.elapsed() < 300000) {
            if (QFileInfo(tmp).size() > 0) {
                caught = true;
                break;
            }
            QTest::qWait(2);
        }
        const qint64 partial = QFileInfo(tmp).size();
        p.kill();
        QVERIFY(p.waitForFinished(60000));
        QVERIFY2(caught, "the run ended before its CSV temporary had any data");
        QVERIFY(partial > 0);
        QCOMPARE(p.exitStatus(), QProcess::CrashExit);
        QCOMPARE(QByteArray::fromStdString(clitest::readAll(csv)), oldCsv);
        QCOMPARE(QByteArray::fromStdString(clitest::readAll(xml)), oldXml);

        // The next complete run replaces both (and its own temporaries go).
        const clitest::Run r =
            clitest::cli({"run", sample(), "--runs", "3", "--threads", "1", "--csv", csv, "--xml", xml, "--quiet"});
        QCOMPARE(r.code, 0);
        QVERIFY(clitest::readAll(csv).rfind("INDEX,", 0) == 0);
        QVERIFY(clitest::readAll(xml).find("<SimulationOutput") != std::string::npos ||
            clitest::readAll(xml).find("<?xml") == 0);
        // (the killed process's temporaries stay: nothing ran to remove them)
        const QString killed = ".tmp-" + pid;
        for (const QString& f : QDir(dir.path()).entryList(QDir::Files))
            QVERIFY2(!f.contains(".tmp-") || f.endsWith(killed), qPrintable(f));
    }

    void fullDiskFailsAndKeepsPreviousFile()
    {
        QTemporaryDir dir;
        const QString csv = dir.filePath("out.csv");
        const QByteArray old = "previous csv\n";
        writeBytes(csv, old);
        QProcess p;
        p.setChildProcessModifier([] {
            // In the child, between fork and exec: writes past 16 kB fail
            // with EFBIG, as a full disk fails them with ENOSPC.
            std::signal(SIGXFSZ, SIG_IGN);
            rlimit l{};
            ::getrlimit(RLIMIT_FSIZE, &l);
            l.rlim_cur = 16 * 1024;
            ::setrlimit(RLIMIT_FSIZE, &l);
        });
        p.start(QStringLiteral(ROCKETSIM_CLI),
            {"run", sample(), "--runs", "50", "--threads", "1", "--csv", csv, "--quiet"});
        QVERIFY(p.waitForFinished(300000));
        const QString err = QString::fromUtf8(p.readAllStandardError());
        QCOMPARE(p.exitStatus(), QProcess::NormalExit);
        QCOMPARE(p.exitCode(), 2);
        QVERIFY2(err.contains("out.csv") && err.contains("write failed"), qPrintable(err));
        QCOMPARE(QByteArray::fromStdString(clitest::readAll(csv)), old);
        QCOMPARE(QDir(dir.path()).entryList(QDir::Files), QStringList{"out.csv"});
    }
};

QTEST_GUILESS_MAIN(TestCliSaveSafety)
#include "test_cli_save_safety.moc"
