// Inputs the fuzzers (tests/fuzz) found that made a simcore reader crash,
// throw something other than a runtime_error, or hit undefined behaviour.
// Each is also kept under tests/fuzz/regressions/<target>/ so every fuzz run
// replays it; here each must give the clean error that names the problem.
#include <QtTest>

#include <exception>
#include <functional>
#include <string>

#include "simcore/formats/crs_io.h"
#include "simcore/formats/csv.h"
#include "simcore/core/json.h"
#include "simcore/formats/output_xml.h"
#include "simcore/formats/shard_io.h"
#include "simcore/ensemble/uncertainty.h"
#include "simcore/formats/wind_io.h"

using namespace simcore;

namespace {

/// Run `parse`; it must throw a std::runtime_error whose message contains
/// every one of `expected` (and nothing else may escape).
void verifyCleanError(const std::function<void()>& parse, const QStringList& expected)
{
    QString message;
    bool threw = false;
    try {
        parse();
    } catch (const std::runtime_error& e) {
        threw = true;
        message = QString::fromUtf8(e.what());
    } catch (const std::exception& e) {
        QFAIL(qPrintable(QString("not a runtime_error: ") + e.what()));
    } catch (...) {
        QFAIL("a non-standard exception escaped");
    }
    QVERIFY2(threw, "the input was accepted");
    for (const QString& s : expected)
        QVERIFY2(message.contains(s), qPrintable("'" + message + "' lacks '" + s + "'"));
}

std::string bytes(const QByteArray& a) { return std::string(a.constData(), static_cast<std::size_t>(a.size())); }

std::string regression(const QString& target, const QString& name)
{
    QFile f(QStringLiteral(ROCKETSIM_TEST_DATA_DIR "/../fuzz/regressions/") + target + "/" + name);
    if (!f.open(QIODevice::ReadOnly))
        return {};
    return bytes(f.readAll());
}

} // namespace

class TestFuzzRegressions : public QObject {
    Q_OBJECT
private slots:
    void jsonBadUnicodeEscape()
    {
        // fuzz_json: "\uzzzz" went to std::stoul, whose invalid_argument
        // (a logic_error) escaped the reader.
        verifyCleanError([] { (void)Json::parse(bytes(QByteArray("{\"a\":\"\\uzzzz\"}"))); },
            {"JSON line 1", "'\\u' must be followed by 4 hex digits"});
        verifyCleanError(
            [] { (void)Json::parse(bytes(QByteArray("[\"\\u+1fx\"]"))); }, {"'\\u' must be followed by 4 hex digits"});
        // the valid forms still decode
        QCOMPARE(Json::parse("\"\\u0041\\u00e9\"").toString(), std::string("A\xc3\xa9"));
    }

    void shardHeaderHugeInteger()
    {
        // fuzz_json: "runs": 1e300 was cast to long before the range check
        // (undefined behaviour, reported by UBSan as float-cast-overflow).
        const std::string header = regression("fuzz_json", "header-runs-1e300.json");
        QVERIFY2(!header.empty(), "regression file missing");
        verifyCleanError([&] { (void)ShardHeader::fromJson(Json::parse(header), "shard.json"); },
            {"shard.json", "runs", "expected an integer"});
        for (const char* v : {"1e300", "-1e300", "9.3e18", "1.5"}) {
            Json j = Json::parse(header);
            j["runs"] = Json(std::strtod(v, nullptr));
            verifyCleanError([&] { (void)ShardHeader::fromJson(j, "shard.json"); }, {"runs", "expected an integer"});
        }
    }
};

QTEST_GUILESS_MAIN(TestFuzzRegressions)
#include "test_fuzz_regressions.moc"
