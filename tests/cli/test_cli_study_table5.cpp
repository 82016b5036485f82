// 'rocketsim-cli study' against the paper it re-creates (Eerland et al.,
// Cambridge Rocketry Simulator, section III, Table 5) and against the
// original system's own 100-run export of the standard scenario
// (tests/data/crs/rocket_trajectories.csv), at the paper's 100 runs.
//
// Monte Carlo noise decides the tolerances. The study was flown for seeds
// 1 to 10 (100 runs each, the default common seed for all four scenarios);
// at 50 m blocks the unchanged share came out
//   southerly wind     18.1 28.3 20.1 20.9 22.9 35.7 35.5 29.2 21.1 30.8  (paper 21.5)
//   parachute failure  81.4 79.5 80.9 80.9 84.4 85.2 84.7 80.4 83.4 83.7  (paper 82.5)
//   thrust sigma 5 %   99.3 99.6 100  99.7 99.6 98.8 99.8 97.2 99.9 99.3  (paper 91.4)
// and the added share 56.7-79.3 (wind, paper 76.1) and 11.5-19.2
// (parachute, paper 20.3). The bounds below are the paper's figure plus
// about three times that spread's standard deviation (6.5, 1.9, 6.5 and
// 2.5 points). The thrust row is the known difference: with a common seed
// the thrust scenario shares every other draw with the standard one, so
// its tube nearly coincides with it; the paper's runs drew afresh
// (--independent-seeds reproduces that, but at 100 runs its noise is
// +-15 points, too wide to test; docs/statistics.md has 500-run figures).
// What stays testable is the paper's ordering: thrust changes least, then
// the parachute failure, the wind most.
#include <QtTest>

#include "cli_runner.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <vector>

#include "simcore/core/json.h"
#include "simcore/formats/csv.h"

using namespace clitest;

namespace {

// Table 5 of the paper (typed from the paper, not from cmd_study.cpp):
// added, removed, unchanged (%) at 100, 50 and 20 m blocks.
const std::map<std::string, std::vector<std::array<double, 3>>> kTable5 = {
    {"wind", {{79.7, 78.1, 21.9}, {76.1, 78.5, 21.5}, {75.4, 78.3, 21.7}}},
    {"parachute_failure", {{22.4, 15.7, 84.3}, {20.3, 17.5, 82.5}, {20.7, 18.1, 81.9}}},
    {"thrust", {{21.1, 8.1, 91.9}, {18.2, 8.6, 91.4}, {17.6, 8.6, 91.4}}}};
const char* kBlocks[] = {"100", "50", "20"};

double pct(const simcore::Json& j, const char* scenario, const char* block, const char* key)
{
    return j.find(scenario)->find("blocks")->find(block)->find(key)->toNumber();
}

struct Moments {
    double mean = 0, sd = 0;
    int n = 0;
};

// Two-pass sample mean and standard deviation.
Moments moments(const std::vector<double>& v)
{
    Moments m;
    m.n = static_cast<int>(v.size());
    for (double x : v)
        m.mean += x / m.n;
    double ss = 0;
    for (double x : v)
        ss += (x - m.mean) * (x - m.mean);
    m.sd = std::sqrt(ss / (m.n - 1));
    return m;
}

std::vector<double> apogees(const simcore::TrackSet& s)
{
    std::map<int, double> top;
    for (const simcore::Track& t : s.tracks)
        for (const simcore::TrackPoint& p : t.points)
            top[t.run] = std::max(top[t.run], p.altitude);
    std::vector<double> v;
    for (const auto& [run, z] : top)
        v.push_back(z);
    return v;
}

} // namespace

class TestCliStudyTable5 : public QObject {
    Q_OBJECT
private:
    QTemporaryDir mDir;
    QString mStudy;
    simcore::Json mJson;

private slots:
    void initTestCase()
    {
        QVERIFY(mDir.isValid());
        mStudy = mDir.filePath("study");
        const Run r =
            cli({"study", mStudy, "--runs", "100", "--seed", "1", "--quiet", "--resources", ROCKETSIM_RESOURCES_DIR});
        QVERIFY2(r.code == 0, qPrintable(r.err + r.out));
        mJson = readJson(mStudy + "/comparison.json");
        QVERIFY(mJson.find("wind"));
    }

    void printedPaperFiguresAreThePapers()
    {
        // comparison.json echoes the paper's table beside ours.
        for (const auto& [sc, rows] : kTable5)
            for (int b = 0; b < 3; ++b) {
                const simcore::Json* o = mJson.find("paper")->find(sc)->find("blocks")->find(kBlocks[b]);
                QVERIFY2(o, sc.c_str());
                QCOMPARE(o->find("added_pct")->toNumber(), rows[b][0]);
                QCOMPARE(o->find("removed_pct")->toNumber(), rows[b][1]);
                QCOMPARE(o->find("unchanged_pct")->toNumber(), rows[b][2]);
            }
    }

    void windAndParachuteRowsMatchThePaper()
    {
        for (int b = 0; b < 3; ++b) {
            const double windU = pct(mJson, "wind", kBlocks[b], "unchanged_pct");
            const double windA = pct(mJson, "wind", kBlocks[b], "added_pct");
            const double chuteU = pct(mJson, "parachute_failure", kBlocks[b], "unchanged_pct");
            const double chuteA = pct(mJson, "parachute_failure", kBlocks[b], "added_pct");
            const auto& w = kTable5.at("wind")[b];
            const auto& c = kTable5.at("parachute_failure")[b];
            const QString where = QStringLiteral("%1 m: wind %2 / %3, parachute %4 / %5")
                                      .arg(kBlocks[b])
                                      .arg(windA)
                                      .arg(windU)
                                      .arg(chuteA)
                                      .arg(chuteU);
            QVERIFY2(std::fabs(windU - w[2]) < 20.0, qPrintable(where));
            QVERIFY2(std::fabs(windA - w[0]) < 25.0, qPrintable(where));
            QVERIFY2(std::fabs(chuteU - c[2]) < 6.0, qPrintable(where));
            QVERIFY2(std::fabs(chuteA - c[0]) < 10.0, qPrintable(where));
        }
    }

    void scenariosRankAsInThePaper()
    {
        // "the variable thrust curve shows the least change, followed by the
        // parachute failure conditions, and the changed wind condition shows
        // most change" - at every block size; and removed + unchanged = 100.
        for (const char* b : kBlocks) {
            const double wind = pct(mJson, "wind", b, "unchanged_pct");
            const double chute = pct(mJson, "parachute_failure", b, "unchanged_pct");
            const double thrust = pct(mJson, "thrust", b, "unchanged_pct");
            QVERIFY2(thrust > chute && chute > wind, qPrintable(QString("%1 %2 %3").arg(thrust).arg(chute).arg(wind)));
            QVERIFY2(thrust >= kTable5.at("thrust")[1][2], qPrintable(QString::number(thrust)));
            for (const char* sc : {"wind", "parachute_failure", "thrust"})
                QVERIFY(
                    std::fabs(pct(mJson, sc, b, "removed_pct") + pct(mJson, sc, b, "unchanged_pct") - 100.0) < 1e-9);
        }
    }

    void standardScenarioMatchesTheOriginalsEnsemble()
    {
        // The original's 100 runs of the same standard scenario: mean apogee
        // 2520.4 m, standard deviation 300.1 m (one run failed low, at 518 m).
        const simcore::TrackSet orig =
            simcore::readTrajectoryCsv(ROCKETSIM_TEST_DATA_DIR "/crs/rocket_trajectories.csv");
        const simcore::TrackSet ours = simcore::readTrajectoryCsv((mStudy + "/standard.csv").toStdString());
        const Moments a = moments(apogees(orig)), b = moments(apogees(ours));
        QCOMPARE(a.n, 100);
        QCOMPARE(b.n, 100);
        QVERIFY2(std::fabs(a.mean - 2520.371) < 0.01 && std::fabs(a.sd - 300.113) < 0.01,
            qPrintable(QString("%1 %2").arg(a.mean).arg(a.sd)));
        // Two independent 100-run means: their difference has the standard
        // error sqrt(sa^2/na + sb^2/nb) (some 40 m); allow three of it. Seeds
        // 1-10 gave means of 2463-2533 m.
        const double se = std::sqrt(a.sd * a.sd / a.n + b.sd * b.sd / b.n);
        QVERIFY2(std::fabs(b.mean - a.mean) < 3 * se,
            qPrintable(QString("ours %1 +- %2, original %3 +- %4").arg(b.mean).arg(b.sd).arg(a.mean).arg(a.sd)));
        // The summary's ensemble figures are these tracks' (two-pass here).
        const simcore::Json* e = mJson.find("scenarios")->find("standard")->find("ensemble")->find("apogee_m");
        QVERIFY(std::fabs(e->find("mean")->toNumber() - b.mean) < 0.01);
        QVERIFY(std::fabs(e->find("std")->toNumber() - b.sd) < 0.01);

        // The tubes: most of the original's 1-sigma cells are ours too. Seeds
        // 1-10 shared 62.7-86.4 % of them at 50 m blocks.
        const QString oj = mDir.filePath("orig.json");
        const Run c = cli({"compare", ROCKETSIM_TEST_DATA_DIR "/crs/rocket_trajectories.csv", mStudy + "/standard.csv",
            "--json", oj});
        QCOMPARE(c.code, 0);
        const double unch = readJson(oj).find("blocks")->find("50")->find("unchanged_pct")->toNumber();
        QVERIFY2(unch > 55.0, qPrintable(QString::number(unch)));
    }
};

QTEST_GUILESS_MAIN(TestCliStudyTable5)
#include "test_cli_study_table5.moc"
