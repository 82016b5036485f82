// Ensembles split over processes: run-record serialisation, shard files,
// slicing, joining of CSV / XML parts, shard checks, and the end-to-end
// 'run --shard K/M' + 'merge' against the plain run.
#include <QtTest>

#include "cli_runner.h"

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <limits>
#include <sstream>

#include "args.h"
#include "shard_distribution.h"
#include "shard_plan.h"
#include "simcore/core/input_error.h"
#include "simcore/ensemble/montecarlo.h"
#include "simcore/formats/shard_io.h"
#include "simcore/ensemble/uncertainty.h"

using namespace simcore;

using clitest::readAll;
using clitest::stableSummary;
using clitest::xmlRuns;

namespace {

RunRecord sampleRecord(int run)
{
    RunRecord r;
    r.run = run;
    r.status = run % 3 == 2 ? FlightStatus::Failed : FlightStatus::Ok;
    r.failureReason = r.ok() ? "" : "step collapse at t = 3.25 s";
    r.inputs.cd = 1.0 + 1e-17 * run + 0.1 / 3.0;
    r.inputs.cp = -0.0;
    r.inputs.cn = std::numeric_limits<double>::quiet_NaN();
    r.inputs.thrust = std::numeric_limits<double>::infinity();
    r.inputs.declinationDeg = 0.1 + 0.2;
    r.inputs.windDirectionDeg = std::numeric_limits<double>::denorm_min();
    r.inputs.dispersion.cdScale = 1.0 / 7.0;
    r.inputs.dispersion.windOffsetAltitude = {0.0, 100.0, 1e300};
    r.inputs.dispersion.windOffsetEast = {1.5, -2.5, 3.0};
    r.inputs.dispersion.windOffsetNorth = {0.25, 0.5, 0.75};
    r.inputs.dispersion.failedChuteMask = 0x5u;
    r.summary.apogee = 1234.5678901234567 + run;
    r.summary.minStabilityCal = -1e-300;
    r.summary.landingEast = 0.1 * run;
    FlightEvent e{EventKind::Apogee, 12.5, 0, "apogee \"quoted\"\n", Eigen::Vector3d(1.0 / 3.0, 2.0, 3.0)};
    r.events = {e, FlightEvent{EventKind::Landing, 80.0, 1, "", Eigen::Vector3d::Zero()}};
    Track t;
    t.run = run;
    t.stage = "SingleStage";
    for (int i = 0; i < 5; ++i)
        t.points.push_back(TrackPoint{0.5 * i, 1.0 / (i + 1), 2.0 * i, 3.0 * i * i, 4.0 * i, i / 2});
    r.tracks = {t, Track{run, "Booster", {}}};
    return r;
}

bool sameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

void writeText(const QString& path, const std::string& text)
{
    std::ofstream out(path.toStdString(), std::ios::binary);
    out << text;
}

QString cli() { return QStringLiteral(ROCKETSIM_CLI); }

QString sampleInput() { return QStringLiteral(ROCKETSIM_TEST_DATA_DIR "/crs/SimulationInput.xml"); }

struct Proc {
    int code = -1;
    QString out, err;
};

Proc runCli(const QStringList& args, const QString& workDir = QString())
{
    QProcess p;
    if (!workDir.isEmpty())
        p.setWorkingDirectory(workDir);
    p.start(cli(), args);
    Proc r;
    if (!p.waitForFinished(600000)) {
        p.kill();
        p.waitForFinished();
        r.err = QStringLiteral("timeout");
        return r;
    }
    r.code = p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1;
    r.out = QString::fromUtf8(p.readAllStandardOutput());
    r.err = QString::fromUtf8(p.readAllStandardError());
    return r;
}

} // namespace

class TestCliShard : public QObject {
    Q_OBJECT

private slots:
    void recordRoundTripIsBitExact();
    void truncatedRecordsAreErrorsNotCrashes();
    void shardFileRoundTrip();
    void damagedShardFilesAreNamed();
    void slicesTileTheEnsemble();
    void shardSpecParsing();
    void csvJoinerRenumbersAcrossChunks();
    void xmlPartSplit();
    void checkShardsFindsMissingDuplicateMismatch();
    void engineSlicesEqualWholeEnsemble();
    void shardsAndMergeEqualPlainRun();
    void mergeRejectsBadShardSets();
};

void TestCliShard::recordRoundTripIsBitExact()
{
    std::vector<RunRecord> recs;
    for (int i = 0; i < 4; ++i)
        recs.push_back(sampleRecord(i));
    const std::string blob = serialiseRunRecords(recs);
    const std::vector<RunRecord> back = deserialiseRunRecords(blob, "memory");
    QCOMPARE(back.size(), recs.size());
    for (std::size_t i = 0; i < recs.size(); ++i) {
        const RunRecord &a = recs[i], &b = back[i];
        QCOMPARE(b.run, a.run);
        QVERIFY(b.status == a.status);
        QCOMPARE(b.failureReason, a.failureReason);
        QVERIFY(sameBits(b.inputs.cd, a.inputs.cd));
        QVERIFY(sameBits(b.inputs.cp, a.inputs.cp)); // -0.0 keeps its sign
        QVERIFY(std::isnan(b.inputs.cn));
        QVERIFY(std::isinf(b.inputs.thrust));
        QVERIFY(sameBits(b.inputs.windDirectionDeg, a.inputs.windDirectionDeg));
        QVERIFY(sameBits(b.inputs.dispersion.cdScale, a.inputs.dispersion.cdScale));
        QVERIFY(b.inputs.dispersion.windOffsetAltitude == a.inputs.dispersion.windOffsetAltitude);
        QVERIFY(b.inputs.dispersion.windOffsetNorth == a.inputs.dispersion.windOffsetNorth);
        QCOMPARE(b.inputs.dispersion.failedChuteMask, 0x5u);
        QVERIFY(sameBits(b.summary.apogee, a.summary.apogee));
        QVERIFY(sameBits(b.summary.minStabilityCal, a.summary.minStabilityCal));
        QCOMPARE(b.events.size(), std::size_t(2));
        QVERIFY(b.events[0].kind == EventKind::Apogee);
        QCOMPARE(b.events[0].detail, a.events[0].detail);
        QVERIFY(sameBits(b.events[0].position.x(), 1.0 / 3.0));
        QCOMPARE(b.events[1].body, 1);
        QCOMPARE(b.tracks.size(), std::size_t(2));
        QCOMPARE(b.tracks[0].points.size(), std::size_t(5));
        QCOMPARE(b.tracks[1].stage, std::string("Booster"));
        for (std::size_t j = 0; j < 5; ++j) {
            QVERIFY(sameBits(b.tracks[0].points[j].east, a.tracks[0].points[j].east));
            QCOMPARE(b.tracks[0].points[j].phase, a.tracks[0].points[j].phase);
        }
    }
    // Serialising what was read gives the same bytes again.
    QVERIFY(serialiseRunRecords(back) == blob);
}

void TestCliShard::truncatedRecordsAreErrorsNotCrashes()
{
    const std::string blob = serialiseRunRecords({sampleRecord(1), sampleRecord(2)});
    int errors = 0;
    for (std::size_t len = 0; len < blob.size(); ++len) {
        try {
            deserialiseRunRecords(std::string_view(blob).substr(0, len), "cut.bin");
        } catch (const InputError& e) {
            QVERIFY2(std::string(e.what()).find("cut.bin") != std::string::npos, e.what());
            ++errors;
        }
    }
    QCOMPARE(errors, static_cast<int>(blob.size()));
    // A huge count is refused without trying to allocate it.
    ByteWriter w;
    w.u64(~0ULL);
    QVERIFY_THROWS_EXCEPTION(InputError, deserialiseRunRecords(w.data(), "huge.bin"));
}

void TestCliShard::shardFileRoundTrip()
{
    QTemporaryDir dir;
    const QString csvPart = dir.filePath("part.csv"), xmlPart = dir.filePath("part.xml"),
                  shard = dir.filePath("s.shard");
    writeText(csvPart, "HEADER\n0,5,A,1\n1,5,A,2\n2,6,A,3\n");
    writeText(xmlPart, "<X><Runs>\n<Run>5</Run>\n<Run>6</Run>\n</Runs></X>\n");
    ShardHeader h;
    h.inputDigest = "00000000000000aa";
    h.uncertaintyDigest = "00000000000000bb";
    h.optionsDigest = "00000000000000cc";
    h.runs = 10;
    h.shardCount = 2;
    h.shardIndex = 2;
    h.seed = 18446744073709551557ULL; // above 2^53: must survive as text
    h.runBegin = 5;
    h.runEnd = 10;
    h.completed = 2;
    h.failed = 1;
    h.hasCsv = h.hasXml = true;
    h.csvRows = 3;
    h.context = Json::object();
    h.context["input"] = "in.xml";
    const cli::CsvPart cp = cli::splitCsvPart(csvPart.toStdString());
    QCOMPARE(cp.header, std::string("HEADER"));
    QCOMPARE(cp.rowCount, 3L);
    const cli::XmlPart xp = cli::splitXmlPart(xmlPart.toStdString());
    writeShardFile(shard.toStdString(), h, {sampleRecord(5), sampleRecord(8)}, cp.rows, xp.runs);

    const ShardFile f = readShardFile(shard.toStdString());
    QCOMPARE(f.header.seed, h.seed);
    QCOMPARE(f.header.runBegin, 5L);
    QCOMPARE(f.header.shardIndex, 2);
    QCOMPARE(f.header.context.find("input")->toString(), std::string("in.xml"));
    QCOMPARE(f.records.size(), std::size_t(2));
    QCOMPARE(f.records[1].run, 8);
    std::string csv, xml;
    streamFileRange(
        f.csv, [&](std::string_view c) { csv += c; }, 3); // tiny chunks
    streamFileRange(f.xml, [&](std::string_view c) { xml += c; });
    QCOMPARE(csv, std::string("0,5,A,1\n1,5,A,2\n2,6,A,3\n"));
    QCOMPARE(xml, std::string("<Run>5</Run>\n<Run>6</Run>\n"));
}

void TestCliShard::damagedShardFilesAreNamed()
{
    QTemporaryDir dir;
    const std::string good = dir.filePath("good.shard").toStdString();
    ShardHeader h;
    h.runs = 4;
    h.runBegin = 0;
    h.runEnd = 4;
    h.completed = 1;
    h.context = Json::object();
    writeShardFile(good, h, {sampleRecord(0)});
    QCOMPARE(readShardFile(good).records.size(), std::size_t(1));
    const std::string bytes = readAll(QString::fromStdString(good));

    auto expectError = [&](const std::string& name, const std::string& content, const char* needle) {
        const std::string path = dir.filePath(QString::fromStdString(name)).toStdString();
        writeText(QString::fromStdString(path), content);
        try {
            readShardFile(path);
            QFAIL(("no error for " + name).c_str());
        } catch (const InputError& e) {
            const std::string what = e.what();
            QVERIFY2(what.find(path) != std::string::npos, what.c_str());
            QVERIFY2(what.find(needle) != std::string::npos, what.c_str());
        }
    };
    expectError("truncated.shard", bytes.substr(0, bytes.size() - 20), "");
    std::string flipped = bytes;
    flipped[bytes.size() / 2] ^= 0x01;
    expectError("flipped.shard", flipped, "");
    std::string lastDataByte = bytes;
    lastDataByte[bytes.size() - 17] ^= 0x40; // inside the records, before the checksum
    expectError("checksum.shard", lastDataByte, "checksum");
    expectError("text.shard", "INDEX,ID_STR\n0,0\n", "not");
    expectError("empty.shard", "", "not a shard");
    std::string version = bytes;
    version[10] = 9;
    expectError("version.shard", version, "version 9");
    QVERIFY_THROWS_EXCEPTION(InputError, readShardFile(dir.filePath("absent.shard").toStdString()));
}

void TestCliShard::slicesTileTheEnsemble()
{
    for (long n : {1L, 2L, 7L, 12L, 100L, 1000003L})
        for (int m : {1, 2, 3, 5, 7, 12, 64}) {
            long expectBegin = 0, minSize = n, maxSize = 0;
            for (int k = 0; k < m; ++k) {
                const cli::RunSlice s = cli::sliceOf(n, m, k);
                QCOMPARE(s.begin, expectBegin);
                QVERIFY(s.end >= s.begin);
                minSize = std::min(minSize, s.size());
                maxSize = std::max(maxSize, s.size());
                expectBegin = s.end;
            }
            QCOMPARE(expectBegin, n);
            QVERIFY(maxSize - minSize <= 1);
        }
    QCOMPARE(cli::sliceOf(12, 3, 1).begin, 4L);
    QCOMPARE(cli::sliceOf(12, 3, 1).end, 8L);
    QCOMPARE(cli::describeSlice(cli::sliceOf(12, 3, 1)), std::string("runs 4..7"));
    QCOMPARE(cli::sliceOf(12, 3, 3).size(), 0L); // out of range: empty
}

void TestCliShard::shardSpecParsing()
{
    QCOMPARE(cli::parseShardSpec("1/4").index, 1);
    QCOMPARE(cli::parseShardSpec("4/4").count, 4);
    for (const char* bad : {"0/4", "5/4", "4", "a/4", "1/0", "1/", "/4", "-1/4"})
        QVERIFY_THROWS_EXCEPTION(cli::UsageError, cli::parseShardSpec(bad));
    qputenv("SLURM_ARRAY_TASK_ID", "0");
    qputenv("SLURM_ARRAY_TASK_MIN", "0");
    qputenv("SLURM_ARRAY_TASK_COUNT", "8");
    QCOMPARE(cli::parseShardSpec("slurm").index, 1);
    QCOMPARE(cli::parseShardSpec("slurm").count, 8);
    qputenv("SLURM_ARRAY_TASK_ID", "10");
    qputenv("SLURM_ARRAY_TASK_MIN", "1");
    QCOMPARE(cli::parseShardSpec("slurm/10").index, 10);
    QVERIFY_THROWS_EXCEPTION(cli::UsageError, cli::parseShardSpec("slurm/8")); // 10 > 8
    qunsetenv("SLURM_ARRAY_TASK_ID");
    QVERIFY_THROWS_EXCEPTION(cli::UsageError, cli::parseShardSpec("slurm"));
    qunsetenv("SLURM_ARRAY_TASK_MIN");
    qunsetenv("SLURM_ARRAY_TASK_COUNT");
}

void TestCliShard::csvJoinerRenumbersAcrossChunks()
{
    QTemporaryDir dir;
    const std::string out = dir.filePath("joined.csv").toStdString();
    {
        cli::CsvJoiner j(out, "INDEX,ID_STR,X");
        const std::string part1 = "0,0,a\n1,0,b\n2,1,c\n";
        for (char c : part1) // one byte per chunk: lines cut everywhere
            j.addChunk(std::string_view(&c, 1));
        j.endPart();
        j.addChunk("0,2,d\n1,2,");
        j.addChunk("e"); // last row without newline
        j.endPart();
        j.addChunk("7,3,f\n");
        j.finish();
        QCOMPARE(j.rows(), 6L);
    }
    QCOMPARE(readAll(QString::fromStdString(out)),
        std::string("INDEX,ID_STR,X\n0,0,a\n1,0,b\n2,1,c\n3,2,d\n4,2,e\n5,3,f\n"));
    // Destroyed without finish(): nothing is left behind.
    const std::string none = dir.filePath("none.csv").toStdString();
    {
        cli::CsvJoiner j(none, "H");
        j.addChunk("0,1\n");
    }
    QVERIFY(!QFile::exists(QString::fromStdString(none)));
}

void TestCliShard::xmlPartSplit()
{
    QTemporaryDir dir;
    const QString p = dir.filePath("p.xml");
    writeText(p, "<?xml?>\n<S><Time>x</Time><Runs>\n<Run><N>1</N></Run>\n</Runs></S>\n");
    const cli::XmlPart x = cli::splitXmlPart(p.toStdString());
    QCOMPARE(x.prolog, std::string("<?xml?>\n<S><Time>x</Time><Runs>\n"));
    QCOMPARE(x.epilog, std::string("</Runs></S>\n"));
    std::string runs;
    streamFileRange(x.runs, [&](std::string_view c) { runs += c; });
    QCOMPARE(runs, std::string("<Run><N>1</N></Run>\n"));
    writeText(p, "<S></S>");
    QVERIFY_THROWS_EXCEPTION(std::runtime_error, cli::splitXmlPart(p.toStdString()));
}

void TestCliShard::checkShardsFindsMissingDuplicateMismatch()
{
    auto make = [](int k, int m, long n, std::uint64_t seed, const char* path) {
        ShardFile f;
        f.path = path;
        f.header.runs = n;
        f.header.shardCount = m;
        f.header.shardIndex = k;
        f.header.seed = seed;
        const cli::RunSlice s = cli::sliceOf(n, m, k - 1);
        f.header.runBegin = s.begin;
        f.header.runEnd = s.end;
        f.header.completed = s.size();
        f.header.inputDigest = "d1";
        return f;
    };
    auto joined = [](const std::vector<std::string>& v) {
        std::string s;
        for (const auto& x : v)
            s += x + "\n";
        return s;
    };
    std::vector<ShardFile> ok = {make(3, 3, 12, 7, "c"), make(1, 3, 12, 7, "a"), make(2, 3, 12, 7, "b")};
    QVERIFY(cli::checkShards(ok, false, false).empty());
    QCOMPARE(ok.front().path, std::string("a")); // sorted by K

    std::vector<ShardFile> missing = {make(1, 3, 12, 7, "a"), make(3, 3, 12, 7, "c")};
    std::string m = joined(cli::checkShards(missing, false, false));
    QVERIFY2(m.find("missing shard 2/3 (runs 4..7)") != std::string::npos, m.c_str());

    std::vector<ShardFile> dup = {make(1, 2, 12, 7, "a"), make(1, 2, 12, 7, "a2"), make(2, 2, 12, 7, "b")};
    m = joined(cli::checkShards(dup, false, false));
    QVERIFY2(m.find("a2: duplicate shard 1/2 (also in a)") != std::string::npos, m.c_str());

    std::vector<ShardFile> seed = {make(1, 2, 12, 7, "a"), make(2, 2, 12, 8, "b")};
    m = joined(cli::checkShards(seed, false, false));
    QVERIFY2(m.find("b: different seed (8) from a (7)") != std::string::npos, m.c_str());

    std::vector<ShardFile> input = {make(1, 2, 12, 7, "a"), make(2, 2, 12, 7, "b")};
    input[1].header.inputDigest = "d2";
    m = joined(cli::checkShards(input, false, false));
    QVERIFY2(m.find("b: different input file") != std::string::npos, m.c_str());

    std::vector<ShardFile> n = {make(1, 2, 12, 7, "a"), make(2, 2, 14, 7, "b")};
    m = joined(cli::checkShards(n, false, false));
    QVERIFY2(m.find("b: different number of runs (14) from a (12)") != std::string::npos, m.c_str());

    std::vector<ShardFile> cancelled = {make(1, 2, 12, 7, "a"), make(2, 2, 12, 7, "b")};
    cancelled[1].header.completed = 4;
    cancelled[1].header.cancelled = true;
    m = joined(cli::checkShards(cancelled, true, false));
    QVERIFY2(m.find("b: shard 2/2 is incomplete: 2 of its runs 6..11") != std::string::npos, m.c_str());
    QVERIFY2(m.find("holds no trajectory rows") != std::string::npos, m.c_str());
}

void TestCliShard::engineSlicesEqualWholeEnsemble()
{
    // A stand-in flight whose result depends on every draw: slices flown
    // separately must give exactly the records of the whole ensemble.
    SimulationCase sc;
    const UncertaintySpec u = UncertaintySpec::paperDefaults();
    EnsembleOptions opt;
    opt.runs = 23;
    opt.seed = 424242;
    opt.threads = 3;
    opt.pointsPerPhase = 4;
    opt.flight = [](const SimulationCase&, const FlightOptions& fo) {
        FlightResult r;
        const Dispersion& d = fo.dispersion;
        r.summary.apogee = 1000.0 * d.cdScale * d.thrustScale + d.declinationDeltaDeg;
        r.summary.landingEast = d.azimuthDeltaDeg;
        BodyResult b;
        b.name = "SingleStage";
        for (int i = 0; i < 6; ++i) {
            TrajectorySample s;
            s.time = i;
            s.position = Eigen::Vector3d(i * d.cpScale, i * d.cnScale, r.summary.apogee * i);
            s.phase = i / 3;
            b.samples.push_back(s);
        }
        r.bodies.push_back(b);
        if (d.cdScale > 1.2) {
            r.status = FlightStatus::Failed;
            r.failureReason = "too draggy";
        }
        return r;
    };
    const EnsembleResult whole = runMonteCarlo(sc, u, opt);
    QCOMPARE(whole.completed, 23L);
    const std::string wholeBytes = serialiseRunRecords(whole.runs);
    for (int parts : {1, 2, 3, 5, 23}) {
        std::vector<RunRecord> joined;
        for (int k = 0; k < parts; ++k) {
            EnsembleOptions o = opt;
            const cli::RunSlice s = cli::sliceOf(opt.runs, parts, k);
            o.runBegin = s.begin;
            o.runEnd = s.end;
            o.threads = 1 + k % 2;
            const EnsembleResult part = runMonteCarlo(sc, u, o);
            QCOMPARE(part.completed, s.size());
            for (const RunRecord& r : part.runs)
                joined.push_back(r);
        }
        QVERIFY2(serialiseRunRecords(joined) == wholeBytes, qPrintable(QStringLiteral("%1 parts").arg(parts)));
    }
    // An empty slice is allowed (more ranks than runs).
    EnsembleOptions empty = opt;
    empty.runBegin = empty.runEnd = 5;
    QCOMPARE(runMonteCarlo(sc, u, empty).completed, 0L);
}

void TestCliShard::shardsAndMergeEqualPlainRun()
{
    QTemporaryDir dir;
    const QString in = sampleInput();
    const QStringList common = {QStringLiteral("run"), in, QStringLiteral("--runs"), QStringLiteral("12"),
        QStringLiteral("--seed"), QStringLiteral("77"), QStringLiteral("--threads"), QStringLiteral("2")};
    const Proc plain = runCli(common +
        QStringList{QStringLiteral("--xml"), dir.filePath("plain.xml"), QStringLiteral("--csv"),
            dir.filePath("plain.csv"), QStringLiteral("--summary"), dir.filePath("plain.json")});
    QVERIFY2(plain.code == 0, qPrintable(plain.err));
    QVERIFY(QFile::exists(dir.filePath("plain.csv")));

    for (int m : {1, 3, 5}) {
        QStringList shards;
        for (int k = 1; k <= m; ++k) {
            const QString f = dir.filePath(QStringLiteral("s%1of%2.shard").arg(k).arg(m));
            // Different thread counts per shard: the result must not care.
            const Proc p = runCli(QStringList{QStringLiteral("run"), in, QStringLiteral("--runs"), QStringLiteral("12"),
                QStringLiteral("--seed"), QStringLiteral("77"), QStringLiteral("--threads"), QString::number(1 + k % 2),
                QStringLiteral("--csv"), QStringLiteral("ignored.csv"), QStringLiteral("--xml"),
                QStringLiteral("ignored.xml"), QStringLiteral("--shard"), QStringLiteral("%1/%2").arg(k).arg(m),
                QStringLiteral("--out-shard"), f});
            QVERIFY2(p.code == 0, qPrintable(p.err));
            QVERIFY(QFile::exists(f));
            shards.prepend(f); // any order on the command line
        }
        const QString csv = dir.filePath(QStringLiteral("merged%1.csv").arg(m));
        const QString json = dir.filePath(QStringLiteral("merged%1.json").arg(m));
        const QString xml = dir.filePath(QStringLiteral("merged%1.xml").arg(m));
        const Proc merge = runCli(QStringList{QStringLiteral("merge")} + shards +
            QStringList{QStringLiteral("--csv"), csv, QStringLiteral("--summary"), json, QStringLiteral("--xml"), xml});
        QVERIFY2(merge.code == 0, qPrintable(merge.err));
        QVERIFY2(readAll(csv) == readAll(dir.filePath("plain.csv")), qPrintable(QStringLiteral("CSV, M = %1").arg(m)));
        QVERIFY2(xmlRuns(xml) == xmlRuns(dir.filePath("plain.xml")), qPrintable(QStringLiteral("XML, M = %1").arg(m)));
        QCOMPARE(stableSummary(json), stableSummary(dir.filePath("plain.json")));
    }
}

void TestCliShard::mergeRejectsBadShardSets()
{
    QTemporaryDir dir;
    const QString in = sampleInput();
    auto shard = [&](int k, int m, const QString& seed, const QString& name) {
        return runCli(QStringList{QStringLiteral("run"), in, QStringLiteral("--runs"), QStringLiteral("6"),
            QStringLiteral("--seed"), seed, QStringLiteral("--shard"), QStringLiteral("%1/%2").arg(k).arg(m),
            QStringLiteral("--out-shard"), dir.filePath(name)});
    };
    const Proc first = shard(1, 3, QStringLiteral("5"), QStringLiteral("a1.shard"));
    QVERIFY2(first.code == 0, qPrintable(first.err));
    QCOMPARE(shard(2, 3, QStringLiteral("5"), QStringLiteral("a2.shard")).code, 0);
    QCOMPARE(shard(3, 3, QStringLiteral("5"), QStringLiteral("a3.shard")).code, 0);
    QCOMPARE(shard(2, 3, QStringLiteral("6"), QStringLiteral("b2.shard")).code, 0);

    const QString out = dir.filePath("m.json");
    Proc p = runCli({QStringLiteral("merge"), dir.filePath("a1.shard"), dir.filePath("a3.shard"),
        QStringLiteral("--summary"), out});
    QCOMPARE(p.code, 2);
    QVERIFY2(p.err.contains(QStringLiteral("missing shard 2/3 (runs 2..3)")), qPrintable(p.err));
    QVERIFY(!QFile::exists(out));

    p = runCli({QStringLiteral("merge"), dir.filePath("a1.shard"), dir.filePath("a2.shard"), dir.filePath("a2.shard"),
        dir.filePath("a3.shard"), QStringLiteral("--summary"), out});
    QCOMPARE(p.code, 2);
    QVERIFY2(p.err.contains(QStringLiteral("duplicate shard 2/3")), qPrintable(p.err));

    p = runCli({QStringLiteral("merge"), dir.filePath("a1.shard"), dir.filePath("b2.shard"), dir.filePath("a3.shard"),
        QStringLiteral("--summary"), out});
    QCOMPARE(p.code, 2);
    QVERIFY2(p.err.contains(dir.filePath("b2.shard") + QStringLiteral(": different seed (6)")), qPrintable(p.err));

    // A damaged shard is named.
    std::string bytes = readAll(dir.filePath("a2.shard"));
    bytes.resize(bytes.size() / 2);
    writeText(dir.filePath("cut.shard"), bytes);
    p = runCli({QStringLiteral("merge"), dir.filePath("a1.shard"), dir.filePath("cut.shard"), dir.filePath("a3.shard"),
        QStringLiteral("--summary"), out});
    QCOMPARE(p.code, 2);
    QVERIFY2(p.err.contains(dir.filePath("cut.shard")), qPrintable(p.err));

    // Trajectories asked for, but the shards were flown without --csv.
    p = runCli({QStringLiteral("merge"), dir.filePath("a1.shard"), dir.filePath("a2.shard"), dir.filePath("a3.shard"),
        QStringLiteral("--csv"), dir.filePath("m.csv")});
    QCOMPARE(p.code, 2);
    QVERIFY2(p.err.contains(QStringLiteral("holds no trajectory rows")), qPrintable(p.err));

    // The input changed between the shards and the merge: refused, naming
    // it; the same content under another name (--input) is accepted.
    const QString copy = dir.filePath("copy.xml"), same = dir.filePath("same.xml");
    QVERIFY(QFile::copy(in, copy));
    QVERIFY(QFile::copy(in, same));
    for (int k = 1; k <= 2; ++k) {
        const Proc s = runCli({QStringLiteral("run"), copy, QStringLiteral("--runs"), QStringLiteral("4"),
            QStringLiteral("--shard"), QStringLiteral("%1/2").arg(k), QStringLiteral("--out-shard"),
            dir.filePath(QStringLiteral("c%1.shard").arg(k))});
        QVERIFY2(s.code == 0, qPrintable(s.err));
    }
    const QStringList cShards = {dir.filePath("c1.shard"), dir.filePath("c2.shard")};
    p = runCli(QStringList{QStringLiteral("merge")} + cShards +
        QStringList{QStringLiteral("--input"), same, QStringLiteral("--summary"), dir.filePath("c.json")});
    QVERIFY2(p.code == 0, qPrintable(p.err));
    QVERIFY(QFile::exists(dir.filePath("c.json")));
    std::string text = readAll(copy);
    const std::string from = "<LaunchRailLength>1.0</LaunchRailLength>";
    QVERIFY(text.find(from) != std::string::npos);
    text.replace(text.find(from), from.size(), "<LaunchRailLength>1.5</LaunchRailLength>");
    writeText(copy, text);
    p = runCli(QStringList{QStringLiteral("merge")} + cShards +
        QStringList{QStringLiteral("--summary"), dir.filePath("c2.json")});
    QCOMPARE(p.code, 2);
    QVERIFY2(p.err.contains(copy + QStringLiteral(": changed since the shards were flown")), qPrintable(p.err));
    QVERIFY(!QFile::exists(dir.filePath("c2.json")));

    // --shard without --out-shard, and a bad K/M, are usage errors.
    p = runCli({QStringLiteral("run"), in, QStringLiteral("--runs"), QStringLiteral("6"), QStringLiteral("--shard"),
        QStringLiteral("1/3")});
    QCOMPARE(p.code, 2);
    p = runCli({QStringLiteral("run"), in, QStringLiteral("--runs"), QStringLiteral("6"), QStringLiteral("--shard"),
        QStringLiteral("4/3"), QStringLiteral("--out-shard"), dir.filePath("x.shard")});
    QCOMPARE(p.code, 2);
    QVERIFY2(p.err.contains(QStringLiteral("--shard")), qPrintable(p.err));
}

QTEST_GUILESS_MAIN(TestCliShard)
#include "test_cli_shard.moc"
