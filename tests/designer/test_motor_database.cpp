// The bundled motor database (resources/motors): loading, search, and the
// lookup of motors as OpenRocket design files reference them.
#include <QtTest>

#include <cmath>
#include <cstdlib>
#include <set>
#include <string>

#include "designer/motors/motor.h"
#include "designer/motors/motor_database.h"

using namespace designer;

class TestMotorDatabase : public QObject {
    Q_OBJECT
    MotorDatabase mDb;

private slots:
    void initTestCase()
    {
        mDb.loadDirectory(std::string(ROCKETSIM_RESOURCES_DIR) + "/motors");
        for (const auto& w : mDb.warnings())
            qInfo("motor database: %s", w.c_str());
    }

    void loadsEverything()
    {
        // RASAero_Motors.eng lists 884 motors; four of them have a broken curve
        // (repeated or decreasing times) and are skipped with a warning; the
        // single-motor files repeat some of them (kept once).
        qInfo("motors loaded: %zu, problems: %zu", mDb.size(), mDb.warnings().size());
        QVERIFY(mDb.size() >= 880);
        QVERIFY(mDb.size() <= 884 + 4);
        QCOMPARE(mDb.warnings().size(), std::size_t(4));
        std::set<std::string> classes;
        for (const auto& m : mDb.motors()) {
            classes.insert(m.impulseClass);
            QVERIFY2(validateMotor(m.curve).empty(), m.curve.designation.c_str());
            QVERIFY(m.totalImpulse > 0.0);
        }
        // from A to at least M in the bundled set
        QVERIFY(classes.count("A") && classes.count("G") && classes.count("M"));
        // every problem message names the file and a line
        for (const auto& w : mDb.warnings())
            QVERIFY2(w.find(".eng:") != std::string::npos || w.find(".rse:") != std::string::npos, w.c_str());
    }

    void noDuplicates()
    {
        std::set<std::string> seen;
        int dup = 0;
        for (const auto& m : mDb.motors()) {
            const std::string k = m.manufacturer + "|" + m.commonName + "|" +
                std::to_string(std::lround(m.totalImpulse * 1000)) + "|" +
                std::to_string(std::lround(m.curve.loadedMass * 1e6));
            dup += seen.insert(k).second ? 0 : 1;
        }
        QCOMPARE(dup, 0);
    }

    void manufacturerAliases()
    {
        QCOMPARE(QString::fromStdString(canonicalManufacturer("ES")), QString("Estes"));
        QCOMPARE(QString::fromStdString(canonicalManufacturer("estes industries")), QString("Estes"));
        QCOMPARE(QString::fromStdString(canonicalManufacturer("AT")), QString("AeroTech"));
        QCOMPARE(QString::fromStdString(canonicalManufacturer("Aerotech")), QString("AeroTech"));
        QCOMPARE(QString::fromStdString(canonicalManufacturer("Cesaroni Technology Inc.")), QString("Cesaroni"));
        QCOMPARE(QString::fromStdString(canonicalManufacturer("CTI")), QString("Cesaroni"));
        QCOMPARE(QString::fromStdString(canonicalManufacturer("HT")), QString("HyperTEK"));
        QCOMPARE(QString::fromStdString(canonicalManufacturer("  Acme ")), QString("Acme"));
    }

    void searchByDesignation()
    {
        // "C6" matches the C6-5 style and the plain C6 entries, any case/spacing
        auto r = mDb.search({"", "c 6", 0.0, ""});
        QVERIFY(r.size() >= 2); // Estes (ES) and WECO (SF) at least
        for (auto* m : r)
            QCOMPARE(QString::fromStdString(m->commonName), QString("C6"));
        auto r5 = mDb.search({"", "C6-5", 0.0, ""});
        QCOMPARE(r5.size(), r.size());
        auto es = mDb.search({"Estes", "C6", 0.0, ""});
        QVERIFY(!es.empty());
        for (auto* m : es)
            QCOMPARE(QString::fromStdString(m->manufacturer), QString("Estes"));
        QVERIFY(es.size() < r.size());
        // B6-0 in the file: its common name is B6
        QVERIFY(!mDb.search({"ES", "B6", 0.0, ""}).empty());
        QVERIFY(mDb.search({"", "Z999", 0.0, ""}).empty());
    }

    void searchByDiameterAndClass()
    {
        auto r = mDb.search({"", "", 0.018, "C"});
        QVERIFY(!r.empty());
        for (auto* m : r) {
            QVERIFY(std::abs(m->curve.diameter - 0.018) <= 0.0005);
            QCOMPARE(QString::fromStdString(m->impulseClass), QString("C"));
            QVERIFY(m->totalImpulse > 5.0 && m->totalImpulse <= 10.0);
        }
        auto h38 = mDb.search({"AeroTech", "", 0.038, "H"});
        QVERIFY(!h38.empty());
        for (auto* m : h38)
            QCOMPARE(QString::fromStdString(m->manufacturer), QString("AeroTech"));
    }

    void openRocketLookup()
    {
        // the manufacturer / designation pairs the bundled .ork examples reference
        struct Case {
            const char* mfr;
            const char* des;
            double dia;
            const char* expect;
        };
        const Case cases[] = {
            {"Estes", "C6", 0.018, "C6"},
            {"Estes", "A8", 0.018, "A8"},
            {"Estes", "B4", 0.018, "B4"},
            {"Estes", "B6", 0.018, "B6-0"},
            {"Estes", "A10", 0.013, "A10T"},
            {"Estes", "A3", 0.013, "A3T"},
            {"Estes", "D12", 0.024, "D12"},
            {"AeroTech", "F50T", 0.029, "F50T"},
            {"AeroTech", "J570W", 0.038, "J570W"},
            {"AeroTech", "I59WN", 0.038, "I59WN-P"},
            {"HyperTEK", "2800CC172L-L540", 0.0, "L540"},
            {"AeroTech", "H148R", 0.038, "H148R"},
        };
        for (const auto& c : cases) {
            const MotorEntry* m = mDb.find(c.mfr, c.des, c.dia, 0.0);
            QVERIFY2(m, (std::string(c.mfr) + " " + c.des).c_str());
            QCOMPARE(QString::fromStdString(m->curve.designation), QString(c.expect));
        }
        // Estes C6 by the .ork's figures is the 23.1 g motor
        const MotorEntry* c6 = mDb.find("Estes", "C6", 0.018, 0.07);
        QVERIFY(std::abs(c6->curve.loadedMass - 0.0231) < 1e-12 || std::abs(c6->curve.loadedMass - 0.0240) < 1e-3);
        QCOMPARE(QString::fromStdString(c6->manufacturer), QString("Estes"));
        // not in the database: Estes E12, Quest C12
        QVERIFY(!mDb.find("Estes", "E12", 0.024));
        QVERIFY(!mDb.find("Quest", "C12", 0.018));
        QVERIFY(!mDb.find("Estes", ""));
    }

    void environmentOverride()
    {
        const std::string def = MotorDatabase::defaultDirectory();
        QVERIFY(def.size() > 7 && def.substr(def.size() - 7) == "/motors");
        qputenv("ROCKETSIM_MOTOR_DIR", QByteArray(ROCKETSIM_TEST_DATA_DIR) + "/motors");
        QCOMPARE(
            QString::fromStdString(MotorDatabase::defaultDirectory()), QString(ROCKETSIM_TEST_DATA_DIR) + "/motors");
        qunsetenv("ROCKETSIM_MOTOR_DIR");
        MotorDatabase small;
        QCOMPARE(small.loadDirectory(std::string(ROCKETSIM_TEST_DATA_DIR) + "/motors"), 6);
        QVERIFY(small.warnings().empty());
        MotorDatabase none;
        QCOMPARE(none.loadDirectory("/nonexistent/motors"), 0);
        QCOMPARE(none.warnings().size(), std::size_t(1));
    }

    void standardIsLoaded() { QVERIFY(MotorDatabase::standard().size() == mDb.size()); }
};

QTEST_GUILESS_MAIN(TestMotorDatabase)
#include "test_motor_database.moc"
