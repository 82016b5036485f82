// Weather members and launch times in the Monte Carlo: each dispersed run
// flies the profile of the member and time it drew, reproducibly, and the
// other inputs' draws stay those of the same ensemble without weather.
#include <QtTest>

#include <cmath>
#include <set>

#include "simcore/ensemble/montecarlo.h"
#include "simcore/weather/weather.h"

using namespace simcore;

namespace {

constexpr std::int64_t kT0 = 1717243200; // 2024-06-01T12:00Z

/// Two times 6 h apart, members 0, 3, 7; the FROM-vector's east component
/// is 10 x member + hours after 12:00Z at every level.
WeatherData weather()
{
    WeatherData d;
    d.file = "made-in-test";
    d.times = {kT0, kT0 + 6 * 3600};
    d.members = {0, 3, 7};
    for (int t = 0; t < 2; ++t)
        for (int m : d.members) {
            WeatherProfile p;
            p.altitude = {0.0, 10000.0};
            p.pressure = {100000.0, 26000.0};
            p.temperature = {288.0, 223.0};
            p.density = {1.2, 0.4};
            p.east = {10.0 * m + 6.0 * t, 10.0 * m + 6.0 * t};
            p.north = {0.0, 0.0};
            d.profiles.push_back(p);
        }
    return d;
}

/// A stand-in flight that reports the case's wind at the ground as its
/// landing point, and the drag scale as its apogee.
FlightResult windFlight(const SimulationCase& sc, const FlightOptions& o)
{
    FlightResult r;
    r.summary.landingEast = sc.wind.east.empty() ? -1.0 : sc.wind.east.front();
    r.summary.apogee = 1000.0 * o.dispersion.cdScale;
    BodyResult b;
    b.name = "SingleStage";
    TrajectorySample s;
    b.samples.push_back(s);
    s.time = 1.0;
    b.samples.push_back(s);
    r.bodies.push_back(b);
    return r;
}

} // namespace

class TestWeatherEnsemble : public QObject {
    Q_OBJECT

private slots:
    void membersAndTimesDrawn()
    {
        SimulationCase sc;
        sc.wind.altitude = {0.0};
        sc.wind.east = {-5.0};
        sc.wind.north = {0.0};
        sc.wind.up = {0.0};
        auto w = std::make_shared<WeatherEnsemble>();
        w->data = weather();
        w->timeBegin = kT0;
        w->timeEnd = kT0 + 6 * 3600;
        sc.weatherEnsemble = w;
        UncertaintySpec u = UncertaintySpec::none();
        u.cd = NormalInput(0.1);
        EnsembleOptions opt;
        opt.runs = 90;
        opt.seed = 42;
        opt.threads = 1;
        opt.keepTracks = false;
        opt.flight = windFlight;
        const EnsembleResult one = runMonteCarlo(sc, u, opt);
        opt.threads = 4;
        const EnsembleResult four = runMonteCarlo(sc, u, opt);
        SimulationCase plain = sc;
        plain.weatherEnsemble.reset();
        const EnsembleResult without = runMonteCarlo(plain, u, opt);
        QCOMPARE(one.runs.size(), std::size_t(90));
        // The nominal run flies the case's own wind.
        QCOMPARE(one.runs[0].summary.landingEast, -5.0);
        QCOMPARE(one.runs[0].inputs.weatherMember, -1);
        std::set<int> seen;
        double tMin = 1e300, tMax = -1e300;
        for (std::size_t i = 1; i < one.runs.size(); ++i) {
            const RunRecord& r = one.runs[i];
            const int m = r.inputs.weatherMember;
            QVERIFY(m == 0 || m == 3 || m == 7);
            seen.insert(m);
            const double hours = static_cast<double>(r.inputs.weatherTime - kT0) / 3600.0;
            QVERIFY(hours >= 0.0 && hours <= 6.0);
            tMin = std::min(tMin, hours);
            tMax = std::max(tMax, hours);
            // the profile of that member at that time, linear in time
            QVERIFY(std::abs(r.summary.landingEast - (10.0 * m + hours)) < 1e-9);
            // reproducible for any thread count
            QCOMPARE(four.runs[i].inputs.weatherMember, m);
            QCOMPARE(four.runs[i].inputs.weatherTime, r.inputs.weatherTime);
            QCOMPARE(four.runs[i].summary.landingEast, r.summary.landingEast);
            // the other inputs are drawn as without weather
            QCOMPARE(without.runs[i].inputs.cd, r.inputs.cd);
            QCOMPARE(without.runs[i].summary.landingEast, -5.0);
        }
        QCOMPARE(seen.size(), std::size_t(3));
        QVERIFY(tMin < 1.0 && tMax > 5.0); // spread over the window
    }

    void fixedMemberAndTime()
    {
        SimulationCase sc;
        auto w = std::make_shared<WeatherEnsemble>();
        w->data = weather();
        w->drawMember = false;
        w->member = 3;
        w->timeBegin = w->timeEnd = kT0 + 3 * 3600;
        sc.weatherEnsemble = w;
        EnsembleOptions opt;
        opt.runs = 5;
        opt.keepTracks = false;
        opt.flight = windFlight;
        const EnsembleResult r = runMonteCarlo(sc, UncertaintySpec::none(), opt);
        for (std::size_t i = 1; i < r.runs.size(); ++i)
            QCOMPARE(r.runs[i].summary.landingEast, 33.0);
    }

    void timeOutsideTheFileFailsTheRun()
    {
        SimulationCase sc;
        auto w = std::make_shared<WeatherEnsemble>();
        w->data = weather();
        w->timeBegin = w->timeEnd = kT0 + 7 * 3600;
        sc.weatherEnsemble = w;
        EnsembleOptions opt;
        opt.runs = 3;
        opt.keepTracks = false;
        opt.flight = windFlight;
        const EnsembleResult r = runMonteCarlo(sc, UncertaintySpec::none(), opt);
        QCOMPARE(r.failed, 2L);
        QVERIFY(QString::fromStdString(r.runs[1].failureReason).contains("does not cover the time"));
    }
};

QTEST_GUILESS_MAIN(TestWeatherEnsemble)
#include "test_weather_ensemble.moc"
