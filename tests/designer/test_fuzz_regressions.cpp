// Inputs the fuzzers found, replayed against the designer's readers: each
// must give a clean error naming the problem, never undefined behaviour.
#include <QtTest>

#include "designer/design_file.h"

class TestDesignerFuzzRegressions : public QObject {
    Q_OBJECT
private slots:
    void componentIdOutOfRange()
    {
        // fuzz_design: id="1.2e96" was converted to an integer unchecked (UB).
        QFile f(QStringLiteral(ROCKETSIM_TEST_DATA_DIR "/../fuzz/regressions/fuzz_design/component-id-out-of-range.rsim"));
        QVERIFY(f.open(QIODevice::ReadOnly));
        const std::string text = f.readAll().toStdString();
        try {
            (void)designer::parseDesign(text, "component-id-out-of-range.rsim");
            QFAIL("expected an error");
        } catch (const std::runtime_error& e) {
            QVERIFY2(QString(e.what()).contains("'id'"), e.what());
        }
    }
};

QTEST_GUILESS_MAIN(TestDesignerFuzzRegressions)
#include "test_fuzz_regressions.moc"
