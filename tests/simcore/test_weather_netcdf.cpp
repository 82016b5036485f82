// ERA5 netCDF files in both Copernicus data store layouts, made here with
// ncgen from CDL text: fields linear in latitude, longitude, time and member,
// so that the profile at a site is known by hand.
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>

#include "simcore/core/input_error.h"
#include "simcore/weather/weather.h"

using namespace simcore;

namespace {

constexpr double kR0 = 6356766.0;
constexpr double kRd = 287.05287;
constexpr double kG0 = 9.80665;
constexpr std::int64_t kT0 = 1717243200; // 2024-06-01T12:00Z

// Level values at 500, 700, 850 hPa.
double level(const std::string& n, int hPa)
{
    const int k = hPa == 500 ? 0 : hPa == 700 ? 1 : 2;
    const double z[] = {55000.0, 29500.0, 14300.0};
    const double t[] = {266.0, 282.0, 290.0};
    const double u[] = {20.0, 12.0, 8.0};
    const double v[] = {6.0, 4.0, 1.0};
    return n == "z" ? z[k] : n == "t" ? t[k] : n == "u" ? u[k] : n == "v" ? v[k] : 0.0;
}

/// The field at (lat, lon east of 262 deg, hours after 12:00Z, member).
double field(const std::string& n, int hPa, double lat, double dlon, double hours, int member)
{
    const double y = lat - 33.0;
    if (n == "z")
        return level(n, hPa) + 80.0 * y + 40.0 * dlon + 10.0 * hours + 15.0 * member;
    if (n == "t")
        return level(n, hPa) + 0.5 * y - 0.2 * dlon + 1.0 * hours + 0.5 * member;
    if (n == "u")
        return level(n, hPa) + 1.0 * y + 0.5 * dlon + 2.0 * hours + member;
    if (n == "v")
        return level(n, hPa) - 0.5 * y + 0.3 * dlon - 1.0 * hours - member;
    if (n == "r")
        return 50.0 + 10.0 * y + 4.0 * dlon;
    return 0.005 + 0.001 * y + 0.0005 * dlon + 0.00025 * member; // q, kg/kg
}

bool ncgen(const QString& cdl, const QString& out, bool nc4)
{
    QProcess p;
    QStringList args;
    if (nc4)
        args << "-k"
             << "nc4";
    args << "-o" << out << cdl;
    p.start("ncgen", args);
    if (!p.waitForFinished(60000) || p.exitCode() != 0) {
        qWarning("ncgen failed: %s", p.readAllStandardError().constData());
        return false;
    }
    return true;
}

struct Layout {
    bool newLayout = false;
    std::vector<double> lat, lon;
    std::vector<int> levels;
    int times = 2;
    int members = 1;
};

std::string num(double v)
{
    char b[64];
    std::snprintf(b, sizeof b, "%.17g", v);
    return b;
}

/// The CDL of a file; the old layout packs z, t, u, v, r as shorts.
std::string cdl(const Layout& L)
{
    const bool nw = L.newLayout;
    const std::string td = nw ? "valid_time" : "time", ld = nw ? "pressure_level" : "level";
    std::string s = "netcdf era5 {\ndimensions:\n";
    s += "  longitude = " + std::to_string(L.lon.size()) + " ;\n  latitude = " + std::to_string(L.lat.size()) +
        " ;\n  " + ld + " = " + std::to_string(L.levels.size()) + " ;\n  " + td + " = " + std::to_string(L.times) +
        " ;\n";
    if (nw)
        s += "  number = " + std::to_string(L.members) + " ;\n";
    s += "variables:\n";
    const std::string ft = nw ? "double" : "float";
    s += "  " + ft + " longitude(longitude) ;\n    longitude:units = \"degrees_east\" ;\n";
    s += "  " + ft + " latitude(latitude) ;\n    latitude:units = \"degrees_north\" ;\n";
    s += std::string("  ") + (nw ? "double" : "int") + " " + ld + "(" + ld + ") ;\n    " + ld + ":units = \"" +
        (nw ? "hPa" : "millibars") + "\" ;\n";
    if (nw) {
        s += "  int64 number(number) ;\n";
        s += "  int64 valid_time(valid_time) ;\n    valid_time:units = \"seconds since 1970-01-01\" ;\n";
    } else
        s += "  int time(time) ;\n    time:units = \"hours since 1900-01-01 00:00:00.0\" ;\n";
    const std::string dims =
        nw ? "(number, valid_time, pressure_level, latitude, longitude)" : "(time, level, latitude, longitude)";
    const std::vector<std::string> names =
        nw ? std::vector<std::string>{"z", "t", "u", "v", "q"} : std::vector<std::string>{"z", "t", "u", "v", "r"};
    struct Pack {
        double scale, offset;
    };
    auto pack = [](const std::string& n) {
        if (n == "z")
            return Pack{1.0, 34000.0};
        if (n == "t")
            return Pack{0.01, 270.0};
        if (n == "r")
            return Pack{0.01, 50.0};
        return Pack{0.01, 0.0};
    };
    for (const std::string& n : names) {
        if (nw)
            s += "  float " + n + dims + " ;\n    " + n + ":_FillValue = NaNf ;\n";
        else {
            const Pack p = pack(n);
            s += "  short " + n + dims + " ;\n    " + n + ":scale_factor = " + num(p.scale) + " ;\n    " + n +
                ":add_offset = " + num(p.offset) + " ;\n    " + n + ":_FillValue = -32767s ;\n    " + n +
                ":missing_value = -32767s ;\n";
        }
    }
    s += "data:\n";
    auto list = [](const std::vector<double>& v) {
        std::string r;
        for (std::size_t i = 0; i < v.size(); ++i)
            r += (i ? ", " : "") + num(v[i]);
        return r + " ;\n";
    };
    s += "  longitude = " + list(L.lon) + "  latitude = " + list(L.lat);
    std::vector<double> lv(L.levels.begin(), L.levels.end());
    s += "  " + ld + " = " + list(lv);
    if (nw) {
        std::vector<double> m, t;
        for (int k = 0; k < L.members; ++k)
            m.push_back(k);
        for (int k = 0; k < L.times; ++k)
            t.push_back(static_cast<double>(kT0 + 3600 * k));
        s += "  number = " + list(m) + "  valid_time = " + list(t);
    } else {
        std::vector<double> t;
        for (int k = 0; k < L.times; ++k)
            t.push_back(static_cast<double>((kT0 + 2208988800LL) / 3600 + k));
        s += "  time = " + list(t);
    }
    for (const std::string& n : names) {
        std::vector<double> vals;
        for (int m = 0; m < (nw ? L.members : 1); ++m)
            for (int t = 0; t < L.times; ++t)
                for (int l : L.levels)
                    for (double la : L.lat)
                        for (double lo : L.lon) {
                            double v = field(n, l, la, std::fmod(lo + 360.0, 360.0) - 262.0, t, m);
                            if (!nw) {
                                const Pack p = pack(n);
                                v = std::llround((v - p.offset) / p.scale);
                                // a missing value away from the site's neighbours
                                if (n == "z" && la == 34.0 && std::fmod(lo + 360.0, 360.0) == 263.5)
                                    v = -32767;
                            }
                            vals.push_back(v);
                        }
        s += "  " + n + " = " + list(vals);
    }
    return s + "}\n";
}

double saturation(double t)
{
    const double c = t - 273.15;
    return 611.2 * std::exp(17.67 * c / (c + 243.5)); // Bolton (1980)
}

} // namespace

class TestWeatherNetcdf : public QObject {
    Q_OBJECT
    QTemporaryDir dir;

    std::string make(const char* name, const Layout& L)
    {
        const QString c = dir.filePath(QString(name) + ".cdl"), out = dir.filePath(QString(name) + ".nc");
        QFile f(c);
        if (!f.open(QIODevice::WriteOnly))
            return {};
        f.write(QByteArray::fromStdString(cdl(L)));
        f.close();
        if (!ncgen(c, out, L.newLayout))
            return {};
        return out.toStdString();
    }

private slots:
    void oldLayoutPackedShorts()
    {
        Layout L;
        L.lat = {34.0, 33.5, 33.0}; // north first, as ERA5
        L.lon = {262.0, 262.5, 263.0, 263.5};
        L.levels = {500, 700, 850};
        const std::string f = make("era5_old", L);
        QVERIFY(!f.empty());
        const WeatherData d = readWeather(f, GeoSite{33.3, -97.3}); // 262.7 east
        QCOMPARE(d.times, (std::vector<std::int64_t>{kT0, kT0 + 3600}));
        QCOMPARE(d.members, std::vector<int>{0});
        for (double hours : {0.0, 0.25, 1.0}) {
            const WeatherProfile p = weatherProfileAt(d, kT0 + static_cast<std::int64_t>(hours * 3600), std::nullopt);
            QCOMPARE(p.size(), std::size_t(3));
            const int levels[] = {850, 700, 500}; // by altitude
            for (std::size_t k = 0; k < 3; ++k) {
                const int L0 = levels[k];
                const double H = field("z", L0, 33.3, 0.7, hours, 0) / kG0;
                const double T = field("t", L0, 33.3, 0.7, hours, 0);
                QVERIFY(std::abs(p.altitude[k] - kR0 * H / (kR0 - H)) < 1e-6);
                QCOMPARE(p.pressure[k], L0 * 100.0);
                QVERIFY(std::abs(p.temperature[k] - T) < 1e-9);
                QVERIFY(std::abs(p.east[k] + field("u", L0, 33.3, 0.7, hours, 0)) < 1e-9);
                QVERIFY(std::abs(p.north[k] + field("v", L0, 33.3, 0.7, hours, 0)) < 1e-9);
                // Relative humidity -> specific humidity -> virtual
                // temperature, at the file's two times; between them the
                // profile is linear in time.
                auto moist = [&](double h) {
                    const double Th = field("t", L0, 33.3, 0.7, h, 0);
                    const double e = field("r", L0, 33.3, 0.7, h, 0) / 100.0 * saturation(Th);
                    return 0.622 * e / (L0 * 100.0 - 0.378 * e);
                };
                const double q = moist(0.0) + hours * (moist(1.0) - moist(0.0));
                const double rho = L0 * 100.0 / (kRd * T * (1.0 + 0.608 * q));
                QVERIFY2(
                    std::abs(p.specificHumidity[k] - q) < 2e-6, qPrintable(QString::number(p.specificHumidity[k] - q)));
                QVERIFY2(std::abs(p.density[k] / rho - 1.0) < 1e-5, qPrintable(QString::number(p.density[k] / rho)));
                QVERIFY(p.density[k] < L0 * 100.0 / (kRd * T)); // moist air is lighter
            }
        }
    }

    void newLayoutFloatsAndMembers()
    {
        Layout L;
        L.newLayout = true;
        L.lat = {33.0, 33.5, 34.0}; // south first
        L.lon = {-98.0, -97.5, -97.0, -96.5};
        L.levels = {850, 700, 500};
        L.members = 3;
        const std::string f = make("era5_new", L);
        QVERIFY(!f.empty());
        const WeatherData d = readWeather(f, GeoSite{33.9, 262.2}); // -97.8
        QCOMPARE(d.members, (std::vector<int>{0, 1, 2}));
        QCOMPARE(d.times.size(), std::size_t(2));
        const WeatherProfile p = weatherProfileAt(d, kT0 + 1800, 2);
        const int levels[] = {850, 700, 500};
        for (std::size_t k = 0; k < 3; ++k) {
            const int L0 = levels[k];
            const double H = field("z", L0, 33.9, 0.2, 0.5, 2) / kG0;
            const double T = field("t", L0, 33.9, 0.2, 0.5, 2);
            const double q = field("q", L0, 33.9, 0.2, 0.5, 2);
            QVERIFY(std::abs(p.altitude[k] - kR0 * H / (kR0 - H)) < 1e-2); // floats
            QVERIFY(std::abs(p.temperature[k] - T) < 1e-4);
            QVERIFY(std::abs(p.specificHumidity[k] - q) < 1e-7);
            QVERIFY(std::abs(p.east[k] + field("u", L0, 33.9, 0.2, 0.5, 2)) < 1e-4);
            QVERIFY(std::abs(p.north[k] + field("v", L0, 33.9, 0.2, 0.5, 2)) < 1e-4);
            QVERIFY(std::abs(p.density[k] / (L0 * 100.0 / (kRd * T * (1.0 + 0.608 * q))) - 1.0) < 1e-5);
        }
        try {
            weatherProfileAt(d, kT0, 3);
            QFAIL("member 3 of 0..2 was accepted");
        } catch (const InputError& e) {
            QVERIFY2(QString(e.what()).contains("member 3"), e.what());
        }
        try {
            readWeather(f, GeoSite{35.0, -97.0});
            QFAIL("a site north of the grid was accepted");
        } catch (const InputError& e) {
            QVERIFY2(QString(e.what()).contains("era5_new.nc"), e.what());
            QVERIFY2(QString(e.what()).contains("latitude 35"), e.what());
        }
    }
};

QTEST_GUILESS_MAIN(TestWeatherNetcdf)
#include "test_weather_netcdf.moc"
