// Inputs the fuzzers found, replayed against the designer's readers: each
// must give a clean error naming the problem, never undefined behaviour.
#include <QtTest>

#include "designer/formats/design_file.h"

namespace {

QString whatParseSays(const std::string& text, const std::string& name)
{
    try {
        (void)designer::parseProject(text, name);
    } catch (const std::runtime_error& e) {
        return QString::fromStdString(e.what());
    }
    return QString();
}

} // namespace

class TestDesignerFuzzRegressions : public QObject {
    Q_OBJECT
private slots:
    void designIdsOutOfRange_data()
    {
        QTest::addColumn<QString>("file");
        QTest::addColumn<QString>("attribute");
        // fuzz_design: id="1.2e96" was converted to an integer unchecked (UB).
        QTest::newRow("component id") << "component-id-out-of-range.rsim"
                                      << "'id'";
        // fuzz_design again, after that fix: the rocket's nextId="1.2e98".
        QTest::newRow("next id") << "next-id-out-of-range.rsim"
                                 << "'nextId'";
    }
    void designIdsOutOfRange()
    {
        QFETCH(QString, file);
        QFETCH(QString, attribute);
        QFile f(QStringLiteral(ROCKETSIM_TEST_DATA_DIR "/../fuzz/regressions/fuzz_design/") + file);
        QVERIFY(f.open(QIODevice::ReadOnly));
        const QString error = whatParseSays(f.readAll().toStdString(), file.toStdString());
        QVERIFY2(error.contains(attribute) && error.contains("whole number below 2^53"), qPrintable(error));
    }

    void stageIdOutOfRange()
    {
        // The same conversion for a stage's id (not found by the fuzzer; the
        // same reader function guards all three).
        QFile f(QStringLiteral(ROCKETSIM_RESOURCES_DIR "/examples/example.rsim"));
        QVERIFY(f.open(QIODevice::ReadOnly));
        std::string text = f.readAll().toStdString();
        const auto at = text.find("<Stage id=\"");
        QVERIFY(at != std::string::npos);
        const auto end = text.find('"', at + 11);
        text.replace(at + 11, end - (at + 11), "3e40");
        const QString error = whatParseSays(text, "stage.rsim");
        QVERIFY2(error.contains("stage.rsim:") && error.contains("'id'") && error.contains("2^53"), qPrintable(error));
        // a fractional id is refused the same way
        text.replace(at + 11, 4, "2.5");
        QVERIFY(whatParseSays(text, "stage.rsim").contains("whole number"));
    }
};

QTEST_GUILESS_MAIN(TestDesignerFuzzRegressions)
#include "test_fuzz_regressions.moc"
