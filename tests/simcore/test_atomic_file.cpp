// simcore::AtomicFile: the previous file survives until commit, a discarded
// write leaves nothing behind, and special files (/dev/null) and symbolic
// links are not replaced by regular files.
#include <QtTest>

#include <sys/stat.h>

#include "simcore/core/atomic_file.h"

using namespace simcore;

namespace {
QByteArray readAll(const QString& path)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}
} // namespace

class TestAtomicFile : public QObject {
    Q_OBJECT
private slots:
    void previousFileSurvivesUntilCommit()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath("out.txt");
        writeFileAtomic(path.toStdString(), "old");
        {
            AtomicFile f(path.toStdString());
            f.stream() << "new";
            f.stream().flush();
            QCOMPARE(readAll(path), QByteArray("old"));
            f.commit();
        }
        QCOMPARE(readAll(path), QByteArray("new"));
        QCOMPARE(QDir(dir.path()).entryList(QDir::Files).size(), 1); // no temporary left
    }
    void discardKeepsOldFileAndLeavesNoTemporary()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath("out.txt");
        writeFileAtomic(path.toStdString(), "old");
        {
            AtomicFile f(path.toStdString());
            f.stream() << "half-written";
        } // destroyed without commit, as on an exception
        QCOMPARE(readAll(path), QByteArray("old"));
        QCOMPARE(QDir(dir.path()).entryList(QDir::Files), QStringList{"out.txt"});
    }
    void devNullStaysADevice()
    {
        // Renaming a temporary over /dev/null would replace the device with
        // a regular file for the whole machine (it happened once).
        writeFileAtomic("/dev/null", "discarded");
        struct stat st {};
        QCOMPARE(::stat("/dev/null", &st), 0);
        QVERIFY(S_ISCHR(st.st_mode));
    }
    void symlinkIsFollowed()
    {
        QTemporaryDir dir;
        const QString real = dir.filePath("real.txt"), link = dir.filePath("link.txt");
        writeFileAtomic(real.toStdString(), "old");
        QVERIFY(QFile::link(real, link));
        writeFileAtomic(link.toStdString(), "new");
        QVERIFY(QFileInfo(link).isSymLink());
        QCOMPARE(readAll(real), QByteArray("new"));
    }
    void unwritableDirectoryNamesTheFile()
    {
        try {
            writeFileAtomic("/nonexistent-dir/x.txt", "x");
            QFAIL("expected an error");
        } catch (const std::runtime_error& e) {
            QVERIFY(QString(e.what()).contains("/nonexistent-dir/x.txt"));
        }
    }
};

QTEST_GUILESS_MAIN(TestAtomicFile)
#include "test_atomic_file.moc"
