// Text weather files made here: a University of Wyoming TEXT:LIST page, IGRA2
// records and Open-Meteo JSON, with values whose profile is known by hand.
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <QTemporaryDir>
#include <QtTest>

#include "simcore/core/input_error.h"
#include "simcore/weather/weather.h"

using namespace simcore;

namespace {

constexpr double kR0 = 6356766.0;
constexpr double kRd = 287.05287;
constexpr double kPi = 3.14159265358979323846;
constexpr double kKnot = 1852.0 / 3600.0;
constexpr std::int64_t kT0 = 1717243200; // 2024-06-01T12:00Z

double geometric(double h) { return kR0 * h / (kR0 - h); }

/// The FROM-vector of a wind of `speed` from `dirDeg` (clockwise from north).
double fromEast(double speed, double dirDeg) { return speed * std::sin(dirDeg * kPi / 180.0); }
double fromNorth(double speed, double dirDeg) { return speed * std::cos(dirDeg * kPi / 180.0); }

/// One TEXT:LIST row, 7 characters a column, blank where a value is missing.
std::string wyomingRow(const std::vector<const char*>& cells)
{
    std::string r;
    for (const char* c : cells) {
        char b[16];
        std::snprintf(b, sizeof b, "%7s", c);
        r += b;
    }
    return r + "\n";
}

std::string wyomingPage()
{
    std::string s = "<HTML>\n<TITLE>University of Wyoming - Radiosonde Data</TITLE>\n<BODY BGCOLOR=\"white\">\n"
                    "<H2>72249 FWD Fort Worth Observations at 12Z 01 Jun 2024</H2>\n<PRE>\n"
                    "-----------------------------------------------------------------------------\n"
                    "   PRES   HGHT   TEMP   DWPT   RELH   MIXR   DRCT   SKNT   THTA   THTE   THTV\n"
                    "    hPa     m      C      C      %    g/kg    deg   knot     K      K      K \n"
                    "-----------------------------------------------------------------------------\n";
    s += wyomingRow({"1000.0", "110", "", "", "", "", "", "", "", "", ""}); // below ground: no temperature
    s += wyomingRow({"991.0", "196", "24.2", "20.2", "78", "15.27", "150", "12", "297.6", "342.5", "300.4"});
    s += wyomingRow({"925.0", "818", "20.6", "16.6", "78", "13.05", "180", "25", "300.1", "338.9", "302.5"});
    s += wyomingRow({"850.0", "1527", "15.0", "10.0", "72", "9.27", "225", "30", "301.6", "329.6", "303.3"});
    s += wyomingRow({"700.0", "3146", "6.2", "-5.8", "42", "3.74", "270", "40", "309.0", "320.9", "309.7"});
    s += wyomingRow({"500.0", "5860", "-8.5", "-30.5", "15", "0.50", "315", "50", "323.4", "325.2", "323.5"});
    s += "</PRE><H3>Station information and sounding indices</H3><PRE>\n"
         "                         Station identifier: FWD\n"
         "                             Station number: 72249\n"
         "                           Observation time: 240601/1200\n"
         "                           Station latitude: 32.83\n"
         "                          Station longitude: -97.30\n"
         "                          Station elevation: 196.0\n"
         "</PRE>\n</BODY></HTML>\n";
    return s;
}

std::string igraHeader(int y, int m, int d, int h, int nlev)
{
    char b[128];
    std::snprintf(b, sizeof b, "#%-11s %4d %02d %02d %02d %04d %4d %-8s %-8s %7d %8d\n", "USM00072249", y, m, d, h,
        1104, nlev, "ncdc-nws", "ncdc-nws", 328300, -973000);
    return b;
}

std::string igraLevel(int t1, int t2, int p, int gph, int temp, int rh, int dpdp, int wdir, int wspd)
{
    char b[128];
    std::snprintf(b, sizeof b, "%d%d %5d %6d%c%5d%c%5d%c%5d %5d %5d %5d\n", t1, t2, -9999, p, 'B', gph, 'B', temp, 'B',
        rh, dpdp, wdir, wspd);
    return b;
}

/// Two IGRA2 soundings 12 h apart: the second 24 m higher, 1.2 K warmer,
/// 1.2 m/s faster at every level.
std::string igraFile()
{
    std::string s;
    for (int k = 0; k < 2; ++k) {
        const int dz = 24 * k, dt = 12 * k, dv = 12 * k;
        s += k == 0 ? igraHeader(2024, 6, 1, 12, 6) : igraHeader(2024, 6, 2, 0, 6);
        s += igraLevel(2, 1, 99100, 196 + dz, 242 + dt, 780, -9999, 150, 62 + dv);
        s += igraLevel(1, 0, 92500, 818 + dz, 206 + dt, -9999, 40, 180, 129 + dv);
        s += igraLevel(1, 0, 85000, 1527 + dz, 150 + dt, 720, -9999, 225, 154 + dv);
        s += igraLevel(2, 0, 80000, -9999, 120 + dt, -9999, -9999, -9999, -9999);  // no height: left out
        s += igraLevel(1, 0, 70000, 3146 + dz, 62 + dt, 420, -9999, -9999, -9999); // no wind: interpolated
        s += igraLevel(1, 0, 50000, 5860 + dz, -85 + dt, 150, -9999, 315, 257 + dv);
    }
    return s;
}

/// Open-Meteo hourly pressure-level JSON at two hours (local time UTC-5),
/// members 0 (no suffix) and 1 (_member01); member 1 is 2 K warmer.
std::string openMeteo(bool withHeights = true)
{
    const int levels[] = {850, 700, 500};
    const double t[] = {15.0, 6.0, -8.0}, spd[] = {36.0, 72.0, 108.0}, dir[] = {200.0, 250.0, 300.0},
                 gph[] = {1500.0, 3100.0, 5800.0};
    std::string h = "\"time\":[\"2024-06-01T07:00\",\"2024-06-01T08:00\"]";
    std::string u = "\"time\":\"iso8601\"";
    for (int m = 0; m < 2; ++m)
        for (int k = 0; k < 3; ++k) {
            const std::string sfx = std::to_string(levels[k]) + "hPa" + (m ? "_member01" : "");
            char b[512];
            std::snprintf(b, sizeof b,
                ",\"temperature_%s\":[%g,%g],\"wind_speed_%s\":[%g,%g],\"wind_direction_%s\":[%g,%g]", sfx.c_str(),
                t[k] + 2.0 * m, t[k] + 2.0 * m + 1.0, sfx.c_str(), spd[k], spd[k] + 3.6, sfx.c_str(), dir[k],
                dir[k] + 10.0);
            h += b;
            if (withHeights) {
                std::snprintf(b, sizeof b, ",\"geopotential_height_%s\":[%g,%g]", sfx.c_str(), gph[k], gph[k] + 10.0);
                h += b;
            }
            u += ",\"temperature_" + sfx + "\":\"°C\",\"wind_speed_" + sfx + "\":\"km/h\"";
        }
    return "{\"latitude\":32.8,\"longitude\":-97.3,\"elevation\":196.0,\"utc_offset_seconds\":-18000,"
           "\"timezone\":\"America/Chicago\",\"hourly_units\":{" +
        u + "},\"hourly\":{" + h + "}}\n";
}

} // namespace

class TestWeatherText : public QObject {
    Q_OBJECT
    QTemporaryDir dir;

    std::string write(const char* name, const std::string& text)
    {
        const std::string p = dir.filePath(name).toStdString();
        FILE* f = std::fopen(p.c_str(), "wb");
        std::fwrite(text.data(), 1, text.size(), f);
        std::fclose(f);
        return p;
    }

private slots:
    void wyomingSounding()
    {
        const std::string f = write("72249.html", wyomingPage());
        QVERIFY(isWeatherFile(f));
        const WeatherData d = readWeather(f, std::nullopt);
        QVERIFY(d.station);
        QCOMPARE(d.site.latitudeDeg, 32.83);
        QCOMPARE(d.site.longitudeDeg, -97.30);
        QCOMPARE(d.times, std::vector<std::int64_t>{kT0});
        const WeatherProfile p = weatherProfileAt(d, std::nullopt, std::nullopt);
        QCOMPARE(p.size(), std::size_t(5)); // the 1000 hPa row has no temperature
        // 850 hPa: 1527 gpm, 15.0 C, 9.27 g/kg, from 225 deg at 30 kn.
        const std::size_t k = 2;
        QCOMPARE(p.pressure[k], 85000.0);
        QVERIFY(std::abs(p.altitude[k] - geometric(1527.0)) < 1e-9);
        QVERIFY(std::abs(p.temperature[k] - 288.15) < 1e-9);
        QVERIFY(std::abs(p.east[k] - fromEast(30 * kKnot, 225.0)) < 1e-9);
        QVERIFY(std::abs(p.north[k] - fromNorth(30 * kKnot, 225.0)) < 1e-9);
        QVERIFY(p.east[k] < 0.0 && p.north[k] < 0.0); // from the south-west: the FROM-vector points there
        const double q = 0.00927 / 1.00927;
        QVERIFY(std::abs(p.specificHumidity[k] - q) < 1e-12);
        QVERIFY(std::abs(p.density[k] - 85000.0 / (kRd * 288.15 * (1.0 + 0.6078 * q))) < 1e-5);
        // far away from the station: a warning, not a refusal
        const WeatherData far = readWeather(f, GeoSite{40.0, -105.0});
        QCOMPARE(far.warnings.size(), std::size_t(1));
        QVERIFY(QString::fromStdString(far.warnings[0]).contains("km from the file's station"));
    }

    void wyomingErrors()
    {
        std::string page = wyomingPage();
        page.replace(page.find("HGHT"), 4, "HIGH");
        const std::string f = write("bad.html", page);
        try {
            readWeather(f, std::nullopt);
            QFAIL("a table without HGHT was accepted");
        } catch (const InputError& e) {
            QVERIFY2(QString(e.what()).contains("bad.html"), e.what());
        }
    }

    void igra2TwoSoundings()
    {
        const std::string f = write("USM00072249-data.txt", igraFile());
        const WeatherData d = readWeather(f, std::nullopt);
        QCOMPARE(d.format, std::string("IGRA2"));
        QCOMPARE(d.times, (std::vector<std::int64_t>{kT0, kT0 + 12 * 3600}));
        QCOMPARE(d.site.latitudeDeg, 32.83);
        QCOMPARE(d.site.longitudeDeg, -97.3);
        const WeatherProfile p0 = weatherProfileAt(d, kT0, std::nullopt);
        QCOMPARE(p0.size(), std::size_t(5)); // 800 hPa has no height
        QCOMPARE(p0.pressure[3], 70000.0);
        // The 700 hPa wind comes from the levels around it, linear in altitude.
        const double z850 = geometric(1527), z700 = geometric(3146), z500 = geometric(5860);
        const double f7 = (z700 - z850) / (z500 - z850);
        const double e850 = fromEast(15.4, 225.0), e500 = fromEast(25.7, 315.0);
        QVERIFY(std::abs(p0.east[3] - (e850 + f7 * (e500 - e850))) < 1e-9);
        // Dew-point depression at 925 hPa gives humidity too.
        QVERIFY(p0.specificHumidity[1] > 0.005);
        // 18:00Z: halfway between the two soundings.
        const WeatherProfile p = weatherProfileAt(d, kT0 + 6 * 3600, std::nullopt);
        QVERIFY(std::abs(p.temperature[2] - (15.6 + 273.15)) < 1e-9);
        QVERIFY(std::abs(p.altitude[2] - geometric(1539.0)) < 1e-3);
        QVERIFY(std::abs(p.east[2] - fromEast(16.0, 225.0)) < 1e-9);
        try {
            weatherProfileAt(d, kT0 - 60, std::nullopt);
            QFAIL("a time before the first sounding was accepted");
        } catch (const InputError& e) {
            QVERIFY2(QString(e.what()).contains("2024-06-01T11:59Z"), e.what());
        }
    }

    void igra2Truncated()
    {
        std::string s = igraFile();
        s.resize(s.size() - 60); // the last level cut off
        const std::string f = write("cut.txt", s);
        try {
            readWeather(f, std::nullopt);
            QFAIL("a truncated file was accepted");
        } catch (const InputError& e) {
            QVERIFY2(QString(e.what()).contains("cut.txt:8"), e.what());
            QVERIFY2(QString(e.what()).contains("NUMLEV"), e.what());
        }
    }

    void openMeteoMembersAndUnits()
    {
        const std::string f = write("open-meteo.json", openMeteo());
        const WeatherData d = readWeather(f, GeoSite{32.8, -97.3});
        QCOMPARE(d.members, (std::vector<int>{0, 1}));
        QCOMPARE(d.times, (std::vector<std::int64_t>{kT0, kT0 + 3600})); // 07:00 at UTC-5
        QVERIFY(d.warnings.empty());
        const WeatherProfile p = weatherProfileAt(d, kT0 + 1800, 1);
        QCOMPARE(p.size(), std::size_t(3));
        // 700 hPa, member 1, halfway: 6 + 2 + 0.5 C, 73.8 km/h from 255 deg, 3105 gpm.
        QVERIFY(std::abs(p.temperature[1] - (8.5 + 273.15)) < 1e-9);
        QVERIFY(std::abs(p.altitude[1] - geometric(3105.0)) < 1e-3);
        // Components blend linearly (not the speed and direction).
        const double e = 0.5 * (fromEast(20.0, 250.0) + fromEast(21.0, 260.0));
        const double n = 0.5 * (fromNorth(20.0, 250.0) + fromNorth(21.0, 260.0));
        QVERIFY(std::abs(p.east[1] - e) < 1e-9);
        QVERIFY(std::abs(p.north[1] - n) < 1e-9);
        QVERIFY(std::abs(p.density[1] - 70000.0 / (kRd * (8.5 + 273.15))) < 1e-9);
        const WeatherProfile p0 = weatherProfileAt(d, kT0, std::nullopt);
        QVERIFY(std::abs(p0.temperature[0] - 288.15) < 1e-9);
    }

    void openMeteoErrors()
    {
        const std::string noGph = write("no-gph.json", openMeteo(false));
        try {
            readWeather(noGph, std::nullopt);
            QFAIL("no geopotential height was accepted");
        } catch (const InputError& e) {
            QVERIFY2(QString(e.what()).contains("geopotential_height"), e.what());
        }
        const std::string broken = write("broken.json", "{\n\"latitude\": 1,\n\"hourly\": {,}\n}");
        try {
            readWeather(broken, std::nullopt);
            QFAIL("broken JSON was accepted");
        } catch (const InputError& e) {
            QVERIFY2(QString(e.what()).contains("broken.json:3"), e.what());
        }
    }

    void otherFilesAreNotWeather()
    {
        const std::string csv = write("wind.csv", "altitude_m,east_mps,north_mps\n0,1,2\n100,2,3\n");
        QVERIFY(!isWeatherFile(csv));
        const std::string xml = write("wind.xml", "<WindProfile><Altitude>0</Altitude></WindProfile>");
        QVERIFY(!isWeatherFile(xml));
        QVERIFY_THROWS_EXCEPTION(InputError, readWeather(csv, std::nullopt));
    }
};

QTEST_GUILESS_MAIN(TestWeatherText)
#include "test_weather_text.moc"
