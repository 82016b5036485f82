// Wind profiles: every original WindProfile file, the CSV forms (components
// and speed/direction), CSV write/read round trip, replacing a case's wind.
#include <QtTest>

#include <QDir>
#include <QTemporaryDir>

#include <cmath>
#include <fstream>

#include "simcore/formats/crs_io.h"
#include "simcore/formats/wind_io.h"

using namespace simcore;

namespace {
const std::string kData = ROCKETSIM_TEST_DATA_DIR "/crs/";
}

class TestWindIo : public QObject {
    Q_OBJECT
private slots:
    void everyOriginalFile_data()
    {
        QTest::addColumn<QString>("file");
        QTest::addColumn<int>("levels");
        QTest::addColumn<QString>("name");
        QTest::newRow("no-wind-isa") << "no-wind-isa.xml" << 100 << "ISA";
        QTest::newRow("wpNWsterly") << "wpNWsterly.xml" << 7 << "wpNWsterly01";
        QTest::newRow("wpNWsterly02") << "wpNWsterly02.xml" << 6 << "wpNWsterly02";
        QTest::newRow("wpNtherly01") << "wpNtherly01.xml" << 7 << "wpNtherly01";
        QTest::newRow("wpNtherly02") << "wpNtherly02.xml" << 39 << "wpNtherly02";
        QTest::newRow("wpSWsterly01") << "wpSWsterly01.xml" << 39 << "wpSWsterly01";
        QTest::newRow("wpSWsterly02") << "wpSWsterly02.xml" << 7 << "wpSWsterly02";
        QTest::newRow("wpSrtherly01") << "wpSrtherly01.xml" << 39 << "wpSrtherly01";
        QTest::newRow("wpSrtherly02") << "wpSrtherly02.xml" << 39 << "wpSrtherly02";
    }
    void everyOriginalFile()
    {
        QFETCH(QString, file);
        QFETCH(int, levels);
        QFETCH(QString, name);
        const WindProfile w = readWindProfileXml(kData + "Atmospheres/" + file.toStdString());
        QCOMPARE(int(w.altitude.size()), levels);
        QCOMPARE(QString::fromStdString(w.name), name);
        QCOMPARE(w.east.size(), w.altitude.size());
        QCOMPARE(w.north.size(), w.altitude.size());
        QCOMPARE(w.up.size(), w.altitude.size());
        QCOMPARE(w.density.size(), w.altitude.size());
        QCOMPARE(w.temperature.size(), w.altitude.size());
        QVERIFY(validateWindProfile(w).empty());
        // The generic reader picks the XML form by content.
        QVERIFY(readWindProfile(kData + "Atmospheres/" + file.toStdString()).altitude == w.altitude);
    }
    void allFilesCovered()
    {
        QCOMPARE(QDir(QString::fromStdString(kData + "Atmospheres")).entryList({"*.xml"}).size(), 9);
    }

    void spotValues()
    {
        const WindProfile n = readWindProfileXml(kData + "Atmospheres/wpNtherly01.xml");
        QCOMPARE(n.altitude[6], 7317.12);
        QCOMPARE(n.north[6], 15.645);       // YWind
        QCOMPARE(n.east[1], -1.1175);       // XWind
        QCOMPARE(n.temperature[0], 288.15); // Theta
        QCOMPARE(n.density[6], 0.489088);   // Rho
        const WindProfile s = readWindProfileXml(kData + "Atmospheres/wpSWsterly02.xml");
        QCOMPARE(s.north[6], -25.2025560894781);
        QCOMPARE(readWindProfileXml(kData + "Atmospheres/wpNWsterly02.xml").altitude[0], 304.88);
    }

    void csvComponents()
    {
        const WindProfile w =
            parseWindCsv("# a comment\n\naltitude_m, east_mps, north_mps\n0,1.5,-2\n# mid\n500,3,4\n", "w.csv");
        QCOMPARE(w.altitude, (std::vector<double>{0.0, 500.0}));
        QCOMPARE(w.east, (std::vector<double>{1.5, 3.0}));
        QCOMPARE(w.north, (std::vector<double>{-2.0, 4.0}));
        QCOMPARE(w.up, (std::vector<double>{0.0, 0.0}));
        QVERIFY(w.density.empty());
        const WindProfile u = parseWindCsv("altitude_m,north_mps,east_mps,up_mps\r\n0,1,2,0.5\r\n", "w.csv");
        QCOMPARE(u.east[0], 2.0); // columns by name, any order, CRLF tolerated
        QCOMPARE(u.north[0], 1.0);
        QCOMPARE(u.up[0], 0.5);
    }

    void csvSpeedDirection()
    {
        // Direction the wind comes FROM, clockwise from north; the profile
        // holds the FROM vector: a 10 m/s easterly (from 90 deg) is (10, 0).
        const WindProfile w =
            parseWindCsv("altitude_m,speed_mps,direction_deg\n0,10,90\n100,10,180\n200,5,0\n300,2,225\n", "w.csv");
        QVERIFY(std::abs(w.east[0] - 10.0) < 1e-12 && std::abs(w.north[0]) < 1e-12);
        QVERIFY(std::abs(w.east[1]) < 1e-12 && std::abs(w.north[1] + 10.0) < 1e-12);
        QVERIFY(std::abs(w.east[2]) < 1e-12 && std::abs(w.north[2] - 5.0) < 1e-12);
        QVERIFY(std::abs(w.east[3] + std::sqrt(2.0)) < 1e-12 && std::abs(w.north[3] + std::sqrt(2.0)) < 1e-12);
        QVERIFY_THROWS_EXCEPTION(InputError, parseWindCsv("altitude_m,speed_mps,direction_deg\n0,-1,0\n", "w.csv"));
        // Mixed forms are ambiguous.
        QVERIFY_THROWS_EXCEPTION(
            InputError, parseWindCsv("altitude_m,speed_mps,direction_deg,east_mps\n0,1,0,1\n", "w.csv"));
    }

    void csvRoundTrip()
    {
        QTemporaryDir dir;
        for (const char* f : {"wpNtherly02.xml", "wpSWsterly02.xml", "no-wind-isa.xml"}) {
            const WindProfile a = readWindProfileXml(kData + "Atmospheres/" + f);
            const std::string path = dir.filePath("w.csv").toStdString();
            writeWindCsv(path, a);
            const WindProfile b = readWindProfile(path); // CSV by content
            QVERIFY(a.altitude == b.altitude);
            QVERIFY(a.east == b.east);
            QVERIFY(a.north == b.north);
            QVERIFY(a.up == b.up);
            QVERIFY(a.density == b.density);
            QVERIFY(a.temperature == b.temperature);
        }
    }

    void replacesTheCaseWind()
    {
        SimulationInput in = readSimulationInput(kData + "SimulationInput.xml");
        const WindProfile w = readWindProfileXml(kData + "Atmospheres/wpSWsterly02.xml");
        applyWindProfile(in.sc, w);
        QVERIFY(in.sc.wind.north == w.north);
        QCOMPARE(in.sc.atmosphere.altitude.size(), std::size_t(100)); // atmosphere kept
        applyWindProfile(in.sc, w, true);
        QVERIFY(in.sc.atmosphere.density == w.density);
        QVERIFY(in.sc.atmosphere.temperature == w.temperature);
    }
};

QTEST_GUILESS_MAIN(TestWindIo)
#include "test_wind_io.moc"
