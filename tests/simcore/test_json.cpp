// simcore::Json over nlohmann-json: the output format the summaries and
// shard headers have (insertion-ordered keys, whole numbers without a
// fraction, shortest round-trip doubles, null for non-finite numbers), the
// reader's strict grammar and its error messages (line, column, byte).
#include <QtTest>

#include <cmath>
#include <limits>

#include "simcore/core/json.h"

using simcore::Json;

namespace {

// The message of the exception f throws ("" if none).
template <class F> QString errorOf(F f)
{
    try {
        f();
    } catch (const std::runtime_error& e) {
        return QString::fromStdString(e.what());
    }
    return {};
}

} // namespace

class TestJson : public QObject {
    Q_OBJECT
private slots:
    void compactFormKeepsInsertionOrder()
    {
        Json j;
        j["zeta"] = 1;
        j["alpha"] = Json::array();
        j["alpha"].push(true);
        j["alpha"].push(false);
        j["alpha"].push(nullptr);
        j["mid"] = "x\"y\n\t\x01";
        j["zeta"] = 2; // replaced in place, not moved to the end
        QCOMPARE(QString::fromStdString(j.dump(-1)),
            QStringLiteral("{\"zeta\":2,\"alpha\":[true,false,null],\"mid\":\"x\\\"y\\n\\t\\u0001\"}"));
    }

    void indentedForm()
    {
        Json j;
        j["a"] = 1;
        j["b"] = Json::array();
        j["c"] = Json::object();
        j["d"] = Json::array();
        j["d"].push(Json(0.5));
        QCOMPARE(QString::fromStdString(j.dump()),
            QStringLiteral("{\n  \"a\": 1,\n  \"b\": [],\n  \"c\": {},\n  \"d\": [\n    0.5\n  ]\n}\n"));
    }

    void numberFormat()
    {
        const auto one = [](double v) { return QString::fromStdString(Json(v).dump(-1)); };
        QCOMPARE(one(0.0), QStringLiteral("0"));
        QCOMPARE(one(-3.0), QStringLiteral("-3"));
        QCOMPARE(one(4096.0), QStringLiteral("4096"));
        QCOMPARE(one(0.1), QStringLiteral("0.1"));
        QCOMPARE(one(1.0 / 3.0), QStringLiteral("0.3333333333333333")); // 16 digits: the shortest that reads back
        QCOMPARE(one(2272.8109047136513), QStringLiteral("2272.8109047136513"));
        QCOMPARE(one(1e300), QStringLiteral("1e+300"));
        QCOMPARE(one(-2.5e-7), QStringLiteral("-2.5e-07"));
        QCOMPARE(one(std::numeric_limits<double>::quiet_NaN()), QStringLiteral("null"));
        QCOMPARE(one(std::numeric_limits<double>::infinity()), QStringLiteral("null"));
        // every double reads back to itself
        for (double v : {0.1, 1.0 / 3.0, 2.0 / 3.0, 6.02214076e23, 1.602176634e-19, 123456.789e-3, M_PI})
            QCOMPARE(Json::parse(Json(v).dump(-1)).toNumber(), v);
    }

    void readsWhatItWrites()
    {
        Json j;
        j["name"] = "Estes C6 \xc3\xa9";
        j["runs"] = 1000;
        j["list"] = Json::array();
        j["list"].push(Json(-1.25));
        j["nested"]["deep"] = "yes";
        const std::string text = j.dump();
        const Json k = Json::parse(text);
        QCOMPARE(k.dump(), text);
        QCOMPARE(k.find("runs")->toNumber(), 1000.0);
        QCOMPARE(k.find("nested")->find("deep")->toString(), std::string("yes"));
        QVERIFY(k.find("missing") == nullptr);
    }

    void unicodeEscapes()
    {
        QCOMPARE(Json::parse("\"\\u0041\\u00e9\"").toString(), std::string("A\xc3\xa9"));
        // a surrogate pair: U+1F680 in UTF-8
        QCOMPARE(Json::parse("\"\\ud83d\\ude80\"").toString(), std::string("\xf0\x9f\x9a\x80"));
        QVERIFY(errorOf([] { (void)Json::parse("\"\\ud83d\""); }).contains("surrogate"));
        // invalid UTF-8 is written as U+FFFD, not an error
        QCOMPARE(Json(std::string("a\xff")).dump(-1), std::string("\"a\xef\xbf\xbd\""));
    }

    void errorsNameLineColumnAndByte()
    {
        QCOMPARE(errorOf([] { (void)Json::parse("{\"a\": }"); }).left(35),
            QStringLiteral("JSON line 1, column 7 (byte 6): syn"));
        const QString multi = errorOf([] { (void)Json::parse("[1,\n2,\n]"); });
        QVERIFY2(multi.startsWith("JSON line 3, column 1 (byte 7): "), qPrintable(multi));
        QVERIFY(errorOf([] { (void)Json::parse("{\"a\":\"\\uzzzz\"}"); }).contains("must be followed by 4 hex digits"));
        QVERIFY(errorOf([] { (void)Json::parse(""); }).contains("JSON line 1, column 1"));
    }

    void strictGrammar()
    {
        for (const char* bad :
            {"[1,]", "{\"a\":1,}", "NaN", "inf", "+1", "0x10", "{} x", "'a'", "[\"a\x01\"]", "{a:1}"})
            QVERIFY2(!errorOf([&] { (void)Json::parse(bad); }).isEmpty(), bad);
        QCOMPARE(Json::parse(" [ 1 , 2 ] \n").toArray().size(), std::size_t(2));
        // beyond 2^53 integers read as the nearest double
        QCOMPARE(Json::parse("9007199254740993").toNumber(), 9007199254740992.0);
        // a repeated key keeps its first place and the last value
        const Json d = Json::parse("{\"a\":1,\"b\":2,\"a\":3}");
        QCOMPARE(d.toObject().size(), std::size_t(2));
        QCOMPARE(d.find("a")->toNumber(), 3.0);
    }

    void nestingIsLimited()
    {
        const auto nested = [](int n) { return std::string(n, '[') + std::string(n, ']'); };
        QVERIFY(Json::parse(nested(200)).isArray());
        QVERIFY(errorOf([&] { (void)Json::parse(nested(201)); }).contains("nesting deeper than 200"));
        QVERIFY(errorOf([&] { (void)Json::parse(std::string(100000, '[')); }).contains("nesting"));
    }
};

QTEST_GUILESS_MAIN(TestJson)
#include "test_json.moc"
