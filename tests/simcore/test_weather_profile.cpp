// A weather profile in a flight: the standard atmosphere above the top
// level, altitudes above the site, UTC times.
#include <cmath>

#include <QtTest>

#include "simcore/flight/flight.h"
#include "simcore/flight/models.h"
#include "simcore/weather/weather.h"

using namespace simcore;

namespace {

WeatherProfile twoLevels()
{
    WeatherProfile p;
    p.altitude = {500.0, 5500.0};
    p.pressure = {95000.0, 50000.0};
    p.temperature = {295.0, 263.0};
    for (std::size_t k = 0; k < 2; ++k)
        p.density.push_back(p.pressure[k] / (287.05287 * p.temperature[k]));
    p.east = {2.0, -8.0};
    p.north = {1.0, 12.0};
    return p;
}

} // namespace

class TestWeatherProfile : public QObject {
    Q_OBJECT

private slots:
    void standardAtmosphereAboveTheTop()
    {
        const WeatherProfile p = twoLevels();
        const WeatherProfile c = continueWithStandardAtmosphere(p);
        QCOMPARE(c.altitude[1], 5500.0);
        QCOMPARE(c.altitude[2], 6000.0); // the next whole kilometre
        QCOMPARE(c.altitude.back(), 86000.0);
        // Continuous at the top level: the first added level differs from
        // the standard's change over 500 m only.
        const AtmosphereState s0 = standardAtmosphere1976(5500.0), s1 = standardAtmosphere1976(6000.0);
        const double dTstd = s1.temperature - s0.temperature;
        const double dT = 263.0 - s0.temperature; // the file's offset at the top
        QVERIFY(std::abs(c.temperature[2] - (263.0 + dTstd + dT * (std::exp(-0.05) - 1.0))) < 1e-9);
        QVERIFY(std::abs(c.pressure[2] / 50000.0 - s1.pressure / s0.pressure) < 1e-12);
        // Far above, the standard atmosphere itself (the offset has faded).
        const AtmosphereState s60 = standardAtmosphere1976(60000.0);
        const std::size_t k60 = 2 + 54;
        QCOMPARE(c.altitude[k60], 60000.0);
        QVERIFY(std::abs(c.temperature[k60] - s60.temperature) <= std::abs(dT) * std::exp(-5.45) * 1.0001);
        // The wind above the top is the top level's.
        QCOMPARE(c.east.back(), -8.0);
        QCOMPARE(c.north.back(), 12.0);
        for (std::size_t k = 1; k < c.size(); ++k) {
            QVERIFY(c.pressure[k] < c.pressure[k - 1]);
            QVERIFY(std::abs(c.density[k] - c.pressure[k] / (287.05287 * c.temperature[k])) < 1e-12);
        }
    }

    void appliedAboveTheSite()
    {
        SimulationCase sc;
        sc.site.altitude = 300.0;
        applyWeather(sc, twoLevels());
        QCOMPARE(sc.atmosphere.kind, AtmosphereKind::Table);
        QCOMPARE(sc.wind.altitude[0], 200.0); // 500 m above sea level
        QCOMPARE(sc.wind.altitude[1], 5200.0);
        QCOMPARE(sc.atmosphere.altitude, sc.wind.altitude);
        QCOMPARE(sc.wind.east[1], -8.0);
        QCOMPARE(sc.wind.up[1], 0.0);
        // The flight's atmosphere at 2700 m above the site (3000 m ASL) is
        // halfway between the two levels.
        AtmosphereModel m(sc.atmosphere, sc.site.altitude);
        QVERIFY(std::abs(m.at(2700.0).temperature - 279.0) < 1e-9);
        QVERIFY(validateCase(sc).size() == validateCase(SimulationCase{}).size()); // nothing new wrong
    }

    void utcTimes()
    {
        QCOMPARE(parseUtcTime("2024-06-01T12:00Z").value(), std::int64_t(1717243200));
        QCOMPARE(parseUtcTime("2024-06-01 12:00:30").value(), std::int64_t(1717243230));
        QCOMPARE(parseUtcTime("1970-01-01T00:00Z").value(), std::int64_t(0));
        QCOMPARE(parseUtcTime("2024-02-29T23:59Z").value(), std::int64_t(1709251140));
        QVERIFY(!parseUtcTime("2023-02-29T00:00Z"));
        QVERIFY(!parseUtcTime("2024-06-01"));
        QVERIFY(!parseUtcTime("2024-06-01T25:00Z"));
        QVERIFY(!parseUtcTime("2024-06-01T12:00Zjunk"));
        QCOMPARE(formatUtcTime(1717243200), std::string("2024-06-01T12:00Z"));
        QCOMPARE(formatUtcTime(1717243230), std::string("2024-06-01T12:00:30Z"));
        QCOMPARE(formatUtcTime(-60), std::string("1969-12-31T23:59Z"));
    }
};

QTEST_GUILESS_MAIN(TestWeatherProfile)
#include "test_weather_profile.moc"
