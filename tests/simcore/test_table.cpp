// Unit tests of the interpolation tables against hand-computed values.
#include <QtTest>

#include "simcore/core/json.h"
#include "simcore/core/table.h"

using namespace simcore;

class TestTable : public QObject {
    Q_OBJECT
private slots:
    void linearInterpolation()
    {
        Table1D t({0.0, 1.0, 3.0}, {10.0, 20.0, 0.0});
        QCOMPARE(t.eval(0.5), 15.0);
        QCOMPARE(t.eval(2.0), 10.0);
        QCOMPARE(t.eval(-1.0), 10.0); // clamped
        QCOMPARE(t.eval(9.0), 0.0);
        std::size_t hint = 0;
        QCOMPARE(t.eval(2.5, &hint), 5.0);
        QCOMPARE(hint, std::size_t(1));
        QCOMPARE(t.eval(0.25, &hint), 12.5);
        QCOMPARE(hint, std::size_t(0));
    }
    void constantTable() { QCOMPARE(Table1D::constant(4.2).eval(100.0), 4.2); }
    void bilinear()
    {
        Table2D t;
        t.x = {0.0, 1.0};
        t.y = {0.0, 10.0};
        t.z = {0.0, 1.0, 2.0, 3.0};
        QCOMPARE(t.eval(0.5, 5.0), 1.5);
        QCOMPARE(t.eval(1.0, 0.0), 2.0);
        QCOMPARE(t.eval(2.0, 20.0), 3.0);
    }
    void jsonRoundTrip()
    {
        Json j;
        j["a"] = 1.5;
        j["b"] = "x\"y";
        j["c"] = Json::array();
        j["c"].push(Json(3));
        const std::string s = j.dump();
        Json k = Json::parse(s);
        QCOMPARE(k.find("a")->toNumber(), 1.5);
        QCOMPARE(QString::fromStdString(k.find("b")->toString()), QString("x\"y"));
        QCOMPARE(k.find("c")->toArray().size(), std::size_t(1));
        QCOMPARE(QString::fromStdString(k.dump()), QString::fromStdString(s));
        QVERIFY_THROWS_EXCEPTION(std::runtime_error, Json::parse("{\"a\": }"));
    }
};

QTEST_GUILESS_MAIN(TestTable)
#include "test_table.moc"
