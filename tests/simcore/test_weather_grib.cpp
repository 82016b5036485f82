// GRIB2 weather files made here from ecCodes' sample template, with fields
// linear in latitude, longitude, time and member so that the profile at a
// site is known by hand (bilinear and linear interpolation are then exact).
#include <cmath>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include <QTemporaryDir>
#include <QtTest>

#include <eccodes.h>

#include "simcore/core/input_error.h"
#include "simcore/weather/weather.h"

using namespace simcore;

namespace {

constexpr double kR0 = 6356766.0;        // US 1976 Earth radius of the geopotential
constexpr double kRd = 287.05287;        // J/(kg K)
constexpr std::int64_t kT0 = 1717243200; // 2024-06-01T12:00Z

struct Grid {
    double lat1 = 36.0, dlat = -1.0; // first latitude and step in scanning order
    int nj = 7;
    double lon1 = 260.0, dlon = 1.0;
    int ni = 7;
    std::vector<int> levels{1000, 850, 700, 500};
    std::vector<int> steps{0, 6}; // hours after 2024-06-01T12:00Z
    std::vector<int> members{};   // empty: deterministic (template 0)
    std::vector<std::string> names{"gh", "t", "u", "v"};
};

// Reference values at 1000/850/700/500 hPa.
double base(const std::string& n, int level)
{
    const int k = level == 1000 ? 0 : level == 850 ? 1 : level == 700 ? 2 : 3;
    const double gh[] = {110.0, 1460.0, 3010.0, 5570.0};
    const double t[] = {300.0, 290.0, 282.0, 266.0};
    const double u[] = {3.0, 8.0, 12.0, 20.0};
    const double v[] = {-2.0, 1.0, 4.0, 6.0};
    return n == "gh" ? gh[k] : n == "t" ? t[k] : n == "u" ? u[k] : v[k];
}

/// The field at (latitude, longitude east of the grid's first, hours, member).
double field(const std::string& n, int level, double lat, double dx, double hours, int member)
{
    const double y = lat - 33.0;
    if (n == "gh")
        return base(n, level) + 10.0 * y + 5.0 * dx + 20.0 * hours / 6.0 + 7.0 * member;
    if (n == "t")
        return base(n, level) + 0.5 * y - 0.2 * dx + 1.0 * hours / 6.0 + 0.1 * member;
    if (n == "u")
        return base(n, level) + 1.0 * y + 0.5 * dx + 2.0 * hours / 6.0 + member;
    return base(n, level) - 0.5 * y + 0.3 * dx - 1.0 * hours / 6.0 - member;
}

void check(int err, const char* what)
{
    if (err)
        qFatal("ecCodes %s: %s", what, codes_get_error_message(err));
}

void writeGrib(const std::string& path, const Grid& g)
{
    FILE* f = std::fopen(path.c_str(), "wb");
    QVERIFY(f);
    const std::vector<int> members = g.members.empty() ? std::vector<int>{-1} : g.members;
    for (int step : g.steps)
        for (int m : members)
            for (int level : g.levels)
                for (const std::string& n : g.names) {
                    codes_handle* h = codes_grib_handle_new_from_samples(nullptr, "regular_ll_pl_grib2");
                    QVERIFY(h);
                    if (m >= 0) {
                        check(codes_set_long(h, "productDefinitionTemplateNumber", 1), "template");
                        check(codes_set_long(h, "typeOfEnsembleForecast", 3), "ensemble type");
                        check(codes_set_long(h, "numberOfForecastsInEnsemble", 10), "ensemble size");
                        check(codes_set_long(h, "perturbationNumber", m), "member");
                    }
                    check(codes_set_string(h, "shortName", n.c_str(), nullptr), "shortName");
                    check(codes_set_string(h, "typeOfLevel", "isobaricInhPa", nullptr), "level type");
                    check(codes_set_long(h, "level", level), "level");
                    check(codes_set_long(h, "dataDate", 20240601), "date");
                    check(codes_set_long(h, "dataTime", 1200), "time");
                    check(codes_set_long(h, "step", step), "step");
                    check(codes_set_long(h, "Ni", g.ni), "Ni");
                    check(codes_set_long(h, "Nj", g.nj), "Nj");
                    check(codes_set_long(h, "jScansPositively", g.dlat > 0 ? 1 : 0), "scan");
                    const double lat2 = g.lat1 + g.dlat * (g.nj - 1);
                    const double lon2 = std::fmod(g.lon1 + g.dlon * (g.ni - 1), 360.0);
                    check(codes_set_double(h, "latitudeOfFirstGridPointInDegrees", g.lat1), "lat1");
                    check(codes_set_double(h, "latitudeOfLastGridPointInDegrees", lat2), "lat2");
                    check(codes_set_double(h, "longitudeOfFirstGridPointInDegrees", g.lon1), "lon1");
                    check(codes_set_double(h, "longitudeOfLastGridPointInDegrees", lon2), "lon2");
                    check(codes_set_double(h, "iDirectionIncrementInDegrees", g.dlon), "di");
                    check(codes_set_double(h, "jDirectionIncrementInDegrees", std::abs(g.dlat)), "dj");
                    check(codes_set_long(h, "bitsPerValue", 24), "bits");
                    std::vector<double> vals(static_cast<std::size_t>(g.ni * g.nj));
                    for (int j = 0; j < g.nj; ++j)
                        for (int i = 0; i < g.ni; ++i)
                            vals[static_cast<std::size_t>(j * g.ni + i)] =
                                field(n, level, g.lat1 + g.dlat * j, g.dlon * i, step, std::max(m, 0));
                    check(codes_set_double_array(h, "values", vals.data(), vals.size()), "values");
                    const void* buf = nullptr;
                    std::size_t size = 0;
                    check(codes_get_message(h, &buf, &size), "message");
                    QCOMPARE(std::fwrite(buf, 1, size, f), size);
                    codes_handle_delete(h);
                }
    std::fclose(f);
}

/// The expected profile at (lat, dx east of the grid's first longitude).
void expectProfile(const WeatherProfile& p, double lat, double dx, double hours, int member, double tol)
{
    const std::vector<int> levels{1000, 850, 700, 500}; // altitude increasing
    QCOMPARE(p.size(), levels.size());
    QVERIFY(p.specificHumidity.empty());
    for (std::size_t k = 0; k < levels.size(); ++k) {
        const int L = levels[k];
        const double H = field("gh", L, lat, dx, hours, member);
        const double T = field("t", L, lat, dx, hours, member);
        QVERIFY2(std::abs(p.altitude[k] - kR0 * H / (kR0 - H)) < tol * 10, qPrintable(QString::number(p.altitude[k])));
        QCOMPARE(p.pressure[k], L * 100.0);
        QVERIFY(std::abs(p.temperature[k] - T) < tol);
        QVERIFY(std::abs(p.density[k] - L * 100.0 / (kRd * T)) < 1e-5);
        // u, v blow TO east / north: the FROM-vector is their opposite.
        QVERIFY(std::abs(p.east[k] + field("u", L, lat, dx, hours, member)) < tol);
        QVERIFY(std::abs(p.north[k] + field("v", L, lat, dx, hours, member)) < tol);
    }
}

} // namespace

class TestWeatherGrib : public QObject {
    Q_OBJECT
    QTemporaryDir dir;
    std::string file(const char* n) { return dir.filePath(n).toStdString(); }

private slots:
    void bilinearBothLongitudeConventions()
    {
        Grid g; // latitudes 36 -> 30 (north first), longitudes 260..266
        writeGrib(file("north_first.grib2"), g);
        for (double lon : {263.3, 263.3 - 360.0}) {
            const WeatherData d = readWeather(file("north_first.grib2"), GeoSite{33.4, lon});
            QCOMPARE(d.times.size(), std::size_t(2));
            QCOMPARE(d.times[0], kT0);
            QCOMPARE(d.times[1], kT0 + 6 * 3600);
            QCOMPARE(d.members, std::vector<int>{0});
            expectProfile(weatherProfileAt(d, std::nullopt, std::nullopt), 33.4, 3.3, 0.0, 0, 1e-3);
        }
    }

    void bothLatitudeOrders()
    {
        Grid g;
        g.lat1 = 30.0;
        g.dlat = 1.0; // south first
        writeGrib(file("south_first.grib2"), g);
        const WeatherData d = readWeather(file("south_first.grib2"), GeoSite{35.75, -99.5});
        expectProfile(weatherProfileAt(d, kT0 + 6 * 3600, std::nullopt), 35.75, 0.5, 6.0, 0, 1e-3);
    }

    void gridAcrossTheZeroMeridian()
    {
        Grid g;
        g.lon1 = 357.0; // 357, 358, 359, 0, 1, 2, 3
        writeGrib(file("greenwich.grib2"), g);
        for (double lon : {0.25, 360.25}) {
            const WeatherData d = readWeather(file("greenwich.grib2"), GeoSite{31.0, lon});
            expectProfile(weatherProfileAt(d, std::nullopt, std::nullopt), 31.0, 3.25, 0.0, 0, 1e-3);
        }
        const WeatherData d = readWeather(file("greenwich.grib2"), GeoSite{31.0, -2.5});
        expectProfile(weatherProfileAt(d, std::nullopt, std::nullopt), 31.0, 0.5, 0.0, 0, 1e-3);
    }

    void timeInterpolation()
    {
        Grid g;
        writeGrib(file("steps.grib2"), g);
        const WeatherData d = readWeather(file("steps.grib2"), GeoSite{32.2, 261.9});
        // 14:15Z is 2.25 h after the first step: linear fields stay exact.
        expectProfile(weatherProfileAt(d, kT0 + 2 * 3600 + 900, std::nullopt), 32.2, 1.9, 2.25, 0, 1e-3);
        expectProfile(weatherProfileAt(d, kT0 + 6 * 3600, std::nullopt), 32.2, 1.9, 6.0, 0, 1e-3);
        try {
            weatherProfileAt(d, kT0 + 7 * 3600, std::nullopt);
            QFAIL("a time after the last step was accepted");
        } catch (const InputError& e) {
            QVERIFY2(QString(e.what()).contains("steps.grib2"), e.what());
            QVERIFY2(QString(e.what()).contains("2024-06-01T19:00Z"), e.what());
            QVERIFY2(QString(e.what()).contains("2024-06-01T18:00Z"), e.what());
        }
    }

    void memberChoice()
    {
        Grid g;
        g.members = {0, 1, 2};
        writeGrib(file("ensemble.grib2"), g);
        const WeatherData d = readWeather(file("ensemble.grib2"), GeoSite{33.0, 262.5});
        QCOMPARE(d.members, (std::vector<int>{0, 1, 2}));
        expectProfile(weatherProfileAt(d, std::nullopt, 2), 33.0, 2.5, 0.0, 2, 1e-3);
        expectProfile(weatherProfileAt(d, kT0 + 3 * 3600, 1), 33.0, 2.5, 3.0, 1, 1e-3);
        expectProfile(weatherProfileAt(d, std::nullopt, std::nullopt), 33.0, 2.5, 0.0, 0, 1e-3);
        try {
            weatherProfileAt(d, std::nullopt, 5);
            QFAIL("an absent member was accepted");
        } catch (const InputError& e) {
            QVERIFY2(QString(e.what()).contains("member 5"), e.what());
            QVERIFY2(QString(e.what()).contains("0 1 2"), e.what());
        }
    }

    void siteOutsideTheGrid()
    {
        Grid g;
        writeGrib(file("small.grib2"), g);
        try {
            readWeather(file("small.grib2"), GeoSite{40.0, 263.0});
            QFAIL("a site north of the grid was accepted");
        } catch (const InputError& e) {
            QVERIFY2(QString(e.what()).contains("small.grib2"), e.what());
            QVERIFY2(QString(e.what()).contains("latitude 40"), e.what());
        }
        try {
            readWeather(file("small.grib2"), GeoSite{33.0, -80.0});
            QFAIL("a site east of the grid was accepted");
        } catch (const InputError& e) {
            QVERIFY2(QString(e.what()).contains("longitude -80"), e.what());
        }
        try {
            readWeather(file("small.grib2"), std::nullopt);
            QFAIL("a grid without a site was accepted");
        } catch (const InputError& e) {
            QVERIFY2(QString(e.what()).contains("site"), e.what());
        }
    }

    void missingVariable()
    {
        Grid g;
        g.names = {"gh", "u", "v"};
        writeGrib(file("no_t.grib2"), g);
        try {
            readWeather(file("no_t.grib2"), GeoSite{33.0, 263.0});
            QFAIL("a file without temperature was accepted");
        } catch (const InputError& e) {
            QVERIFY2(QString(e.what()).contains("temperature (t)"), e.what());
        }
    }

    void notGrib()
    {
        const std::string p = file("broken.grib2");
        FILE* f = std::fopen(p.c_str(), "wb");
        std::fputs("GRIB this is not a message", f);
        std::fclose(f);
        QVERIFY_THROWS_EXCEPTION(InputError, readWeather(p, GeoSite{33.0, 263.0}));
    }
};

QTEST_GUILESS_MAIN(TestWeatherGrib)
#include "test_weather_grib.moc"
