// Where the programs look for their data (designer/formats/data_directories.h):
// an installed program beside its own share/ directory, a program in the
// build tree in the source tree's resources/, and never the source tree for a
// program outside the build tree.
#include <QtTest>

#include <QDir>
#include <QTemporaryDir>

#include "designer/formats/data_directories.h"
#include "designer/resources.h"

using designer::DataDirectories;
using designer::dataDirectoriesFor;
namespace fs = std::filesystem;

class TestDataDirectories : public QObject {
    Q_OBJECT

private slots:
    void installedLayoutIsFoundFromTheExecutable()
    {
        QTemporaryDir root;
        QVERIFY(root.isValid());
        const fs::path prefix = root.path().toStdString();
        fs::create_directories(prefix / "bin");
        fs::create_directories(prefix / "share/rocketsim/motors");
        const DataDirectories d = dataDirectoriesFor(prefix / "bin/rocketsim-cli");
        QCOMPARE(d.resources, prefix / "share/rocketsim");
        QCOMPARE(d.documentation, prefix / "share/doc/rocketsim");
        QCOMPARE(d.translations, prefix / "share/rocketsim/translations");
    }

    void buildTreeUsesTheSourceResources()
    {
        const DataDirectories d = dataDirectoriesFor(fs::path(ROCKETSIM_BINARY_DIR) / "app/rocketsim-cli");
        QCOMPARE(d.resources.lexically_normal(), fs::path(ROCKETSIM_RESOURCES_DIR).lexically_normal());
        QVERIFY(fs::exists(d.documentation / "user-guide.md"));
        QVERIFY(d.translations.empty()); // the build tree's programs use their embedded translations
    }

    void installInsideTheBuildTreeIsStillAnInstall()
    {
        QTemporaryDir root(QStringLiteral(ROCKETSIM_BINARY_DIR "/test_data_directories_XXXXXX"));
        QVERIFY(root.isValid());
        const fs::path prefix = root.path().toStdString();
        fs::create_directories(prefix / "share/rocketsim");
        QCOMPARE(dataDirectoriesFor(prefix / "bin/rocketsim").resources, prefix / "share/rocketsim");
    }

    void outsideTheBuildTreeNeverTheSourceTree()
    {
        // No data installed there: the answer is the (missing) installed
        // directory, so that errors name where the data should be.
        const DataDirectories d = dataDirectoriesFor("/nonexistent/opt/rocketsim/bin/rocketsim");
        QCOMPARE(d.resources, fs::path("/nonexistent/opt/rocketsim/share/rocketsim"));
        QCOMPARE(d.documentation, fs::path("/nonexistent/opt/rocketsim/share/doc/rocketsim"));
    }

    void environmentOverridesTheResources()
    {
        qputenv("ROCKETSIM_RESOURCES_DIR", "/somewhere/else");
        const DataDirectories d = designer::dataDirectories();
        qunsetenv("ROCKETSIM_RESOURCES_DIR");
        QCOMPARE(d.resources, fs::path("/somewhere/else"));
        QCOMPARE(designer::resourcesDirectory(), fs::path(ROCKETSIM_RESOURCES_DIR).lexically_normal().string());
    }
};

QTEST_GUILESS_MAIN(TestDataDirectories)
#include "test_data_directories.moc"
