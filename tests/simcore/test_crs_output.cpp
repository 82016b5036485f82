// SimulationOutput.xml: reading the original's sample, streaming atomic
// writer (short and long form), write/read round trip.
#include <QtTest>

#include <QDir>
#include <QFile>
#include <QTemporaryDir>

#include <fstream>
#include <sstream>

#include "simcore/formats/csv.h"
#include "simcore/formats/output_xml.h"

using namespace simcore;

namespace {

const std::string kData = ROCKETSIM_TEST_DATA_DIR "/crs/";

std::string slurp(const std::string& path)
{
    std::ifstream in(path, std::ios::binary);
    std::ostringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

// Body 0 climbs to apogee at t = 2, opens a canopy at t = 2.5 and lands at
// t = 4; body 1 (a booster) separates at t = 1 and lands at t = 3.
FlightResult makeResult(double shift)
{
    FlightResult r;
    for (int b = 0; b < 2; ++b) {
        BodyResult body;
        body.name = b == 0 ? "UpperStage" : "Booster";
        const int n = b == 0 ? 9 : 5;
        for (int i = 0; i < n; ++i) {
            TrajectorySample s;
            s.time = (b == 0 ? 0.5 : 0.25 * 2) * i + (b == 0 ? 0.0 : 1.0);
            const double t = s.time;
            s.position = Eigen::Vector3d(shift + 2.0 * t, -1.0 * t, 40.0 * t * (4.0 - t) + 0.001);
            s.velocity = Eigen::Vector3d(2.0, -1.0, 40.0 * (4.0 - 2.0 * t));
            s.attitude = Eigen::Quaterniond(Eigen::AngleAxisd(0.1 * t, Eigen::Vector3d::UnitX()));
            s.mach = 0.01 * i;
            s.thrust = i < 2 ? 100.0 : 0.0;
            s.mass = 5.0 - 0.1 * i;
            s.phase = b == 0 ? (t > 2.5 ? 2 : t > 2.0 ? 1 : 0) : 1;
            body.samples.push_back(s);
        }
        body.landed = true;
        body.landingTime = body.samples.back().time;
        body.landingPosition = body.samples.back().position;
        body.apogeeTime = 2.0;
        body.apogeePosition = Eigen::Vector3d(shift + 4.0, -2.0, 160.001);
        body.apogeeAltitude = 160.001;
        r.bodies.push_back(body);
    }
    r.events.push_back({EventKind::Launch, 0.0, 0, "", Eigen::Vector3d::Zero()});
    r.events.push_back({EventKind::Separation, 1.0, 0, "", Eigen::Vector3d::Zero()});
    r.events.push_back({EventKind::Separation, 1.0, 1, "", Eigen::Vector3d::Zero()});
    r.events.push_back({EventKind::Apogee, 2.0, 0, "", Eigen::Vector3d::Zero()});
    r.events.push_back({EventKind::Deployment, 2.5, 0, "main", Eigen::Vector3d::Zero()});
    r.events.push_back({EventKind::Landing, 3.0, 1, "", Eigen::Vector3d::Zero()});
    r.events.push_back({EventKind::Landing, 4.0, 0, "", Eigen::Vector3d::Zero()});
    return r;
}

} // namespace

class TestCrsOutput : public QObject {
    Q_OBJECT
private slots:
    void readsTheOriginalSample()
    {
        const SimulationOutput out = readSimulationOutput(kData + "SimulationOutput-sample.xml");
        QCOMPARE(out.function, std::string("OneStageMonte"));
        QCOMPARE(out.runs.size(), std::size_t(3));
        const OutputRun& nominal = out.runs[0];
        QCOMPARE(nominal.number, 1);
        QCOMPARE(nominal.bodies.size(), std::size_t(1));
        const OutputBody& b = nominal.bodies[0];
        QCOMPARE(b.apogee, Eigen::Vector3d(0, 0, 2613.04));
        QCOMPARE(b.landing.z(), -0.220137);
        QCOMPARE(b.events, (std::vector<double>{22.2246, 22.2346, 669.793}));
        QCOMPARE(b.ascentTime, 22.224645859249488);
        QCOMPARE(b.time.size(), std::size_t(1005));
        QCOMPARE(b.position.size(), std::size_t(1005));
        QCOMPARE(b.time.front(), 0.00153877);
        QCOMPARE(b.position.back().z(), -0.220137);
        // No phases in the original: derived from the events (apogee, deployment).
        QCOMPARE(b.phase.front(), 0);
        QCOMPARE(b.phase.back(), 2);
        int ascent = 0;
        for (std::size_t i = 0; i < b.time.size(); ++i) {
            if (b.time[i] <= 22.2246) {
                QCOMPARE(b.phase[i], 0);
                ++ascent;
            } else if (b.time[i] <= 22.2346) {
                QCOMPARE(b.phase[i], 1);
            } else {
                QCOMPARE(b.phase[i], 2);
            }
        }
        QVERIFY(ascent > 30);
        QCOMPARE(out.runs[2].number, 3);
        QCOMPARE(out.runs[2].bodies[0].apogee, Eigen::Vector3d(278.239, 12.8443, 2939.33));
        const TrackSet ts = tracksFromOutput(out);
        QCOMPARE(ts.tracks.size(), std::size_t(3));
        QCOMPARE(ts.tracks[0].run, 0); // Number 1 = the nominal = ID_STR 0
        QCOMPARE(ts.tracks[2].run, 2);
        QCOMPARE(ts.tracks[0].stage, std::string("SingleStage"));
        QVERIFY(ts.tracks[0].points.back().distance > 2 * 2613.0);
    }

    void eitherTrackFile()
    {
        const TrackSet a = readTrackFile(kData + "SimulationOutput-sample.xml");
        const TrackSet b = readTrackFile(kData + "rocket_trajectories.csv");
        QCOMPARE(a.tracks.size(), std::size_t(3));
        QCOMPARE(b.tracks.size(), std::size_t(100));
    }

    void writeReadRoundTrip()
    {
        QTemporaryDir dir;
        const std::string path = dir.filePath("out.xml").toStdString();
        OutputXmlOptions opt;
        opt.function = "TwoStageMonte";
        opt.siteEast = 100.0;
        opt.siteNorth = -50.0;
        {
            SimulationOutputWriter w(path, opt);
            w.begin();
            w.addRun(0, makeResult(0.0));
            w.addRun(1, makeResult(3.0));
            w.finish();
        }
        const SimulationOutput out = readSimulationOutput(path);
        QCOMPARE(out.function, std::string("TwoStageMonte"));
        QCOMPARE(out.runs.size(), std::size_t(2));
        QCOMPARE(out.runs[0].number, 1);
        QCOMPARE(out.runs[1].number, 2);
        const OutputRun& r1 = out.runs[1];
        QCOMPARE(r1.bodies.size(), std::size_t(2));
        QCOMPARE(r1.bodies[0].name, std::string(""));
        QCOMPARE(r1.bodies[1].name, std::string("Booster"));
        // Offsets by the site, events = separation, apogee, deployment, landing.
        QCOMPARE(r1.bodies[0].apogee, Eigen::Vector3d(107.0, -52.0, 160.001));
        QCOMPARE(r1.bodies[0].events, (std::vector<double>{1.0, 2.0, 2.5, 4.0}));
        QCOMPARE(r1.bodies[1].events, (std::vector<double>{1.0, 3.0}));
        QCOMPARE(r1.bodies[0].ascentTime, 2.0);
        // Tracks equal those the CSV writer makes from the same result.
        const FlightResult fr = makeResult(3.0);
        const TrackSet fromXml = tracksFromOutput(out);
        const TrackSet direct = tracksFromResult(1, fr, LaunchSite{100.0, -50.0, 0.0, 1.0, 0.0, 0.0});
        QCOMPARE(fromXml.tracks.size(), std::size_t(4));
        for (std::size_t b = 0; b < 2; ++b) {
            const Track& got = fromXml.tracks[2 + b];
            const Track& exp = direct.tracks[b];
            QCOMPARE(got.run, 1);
            QCOMPARE(got.points.size(), exp.points.size());
            for (std::size_t i = 0; i < got.points.size(); ++i) {
                QVERIFY(std::abs(got.points[i].time - exp.points[i].time) < 1e-9);
                QVERIFY(std::abs(got.points[i].east - exp.points[i].east) < 1e-7);
                QVERIFY(std::abs(got.points[i].north - exp.points[i].north) < 1e-7);
                QVERIFY(std::abs(got.points[i].altitude - exp.points[i].altitude) < 1e-7);
                QCOMPARE(got.points[i].phase, exp.points[i].phase);
            }
        }
        QCOMPARE(fromXml.tracks[3].stage, std::string("Booster"));
        // Short form: no per-sample velocities.
        QVERIFY(slurp(path).find("<Velocity>") == std::string::npos);
    }

    void longForm()
    {
        QTemporaryDir dir;
        const std::string path = dir.filePath("long.xml").toStdString();
        OutputXmlOptions opt;
        opt.longForm = true;
        SimulationOutputWriter w(path, opt);
        w.addRun(0, makeResult(0.0)); // begin() is implied
        w.finish();
        const std::string text = slurp(path);
        for (const char* tag : {"<Velocity>", "<Attitude>", "<AngularVelocity>", "<Acceleration>", "<Thrust>", "<Drag>",
                 "<NormalForce>", "<Mass>", "<Mach>", "<AngleOfAttack>"})
            QVERIFY2(text.find(tag) != std::string::npos, tag);
        QVERIFY(text.find("<Thrust>100, 100, 0,") != std::string::npos);
        QCOMPARE(readSimulationOutput(path).runs[0].bodies[0].time.size(), std::size_t(9));
    }

    void failedRunIsMarked()
    {
        QTemporaryDir dir;
        const std::string path = dir.filePath("f.xml").toStdString();
        FlightResult r = makeResult(0.0);
        r.status = FlightStatus::Failed;
        r.failureReason = "no landing before MaxTimeSpan <2000 s>";
        SimulationOutputWriter w(path, {});
        w.addRun(0, r);
        w.finish();
        const std::string text = slurp(path);
        QVERIFY(text.find("<Status>failed</Status>") != std::string::npos);
        QVERIFY(text.find("&lt;2000 s&gt;") != std::string::npos);
        QCOMPARE(readSimulationOutput(path).runs.size(), std::size_t(1));
    }

    void unfinishedWriterLeavesNothing()
    {
        QTemporaryDir dir;
        const std::string path = dir.filePath("o.xml").toStdString();
        {
            SimulationOutputWriter w(path, {});
            w.begin();
            w.addRun(0, makeResult(0.0));
        }
        QVERIFY(!QFile::exists(QString::fromStdString(path)));
        QCOMPARE(QDir(dir.path()).entryList(QDir::Files).size(), 0);
    }

    void byteIdenticalForEqualRuns()
    {
        QTemporaryDir dir;
        std::string texts[2];
        for (int k = 0; k < 2; ++k) {
            const std::string path = dir.filePath(QString("o%1.xml").arg(k)).toStdString();
            SimulationOutputWriter w(path, {});
            w.addRun(0, makeResult(0.5));
            w.finish();
            texts[k] = slurp(path);
        }
        QCOMPARE(texts[0], texts[1]);
    }
};

QTEST_GUILESS_MAIN(TestCrsOutput)
#include "test_crs_output.moc"
