// Reading the original system's SimulationInput.xml (the real sample and
// programmatic two-stage cases), the four Function kinds, the parachute
// codes, and its Motor XML files; write/read round trips.
#include <QtTest>

#include <QDir>
#include <QTemporaryDir>

#include <fstream>
#include <sstream>

#include "simcore/formats/crs_io.h"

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

std::string replaceOnce(std::string s, const std::string& from, const std::string& to)
{
    const auto pos = s.find(from);
    if (pos == std::string::npos)
        qFatal("replaceOnce: '%s' not found", from.c_str());
    return s.replace(pos, from.size(), to);
}

void compareTables(const BodyTables& a, const BodyTables& b)
{
    QCOMPARE(a.name, b.name);
    QVERIFY(a.time == b.time);
    QVERIFY(a.thrust == b.thrust);
    QVERIFY(a.mass == b.mass);
    QVERIFY(a.ixx == b.ixx && a.iyy == b.iyy && a.izz == b.izz);
    QVERIFY(a.ixy == b.ixy && a.ixz == b.ixz && a.iyz == b.iyz);
    QVERIFY(a.cg == b.cg);
    QVERIFY(a.jetDamping == b.jetDamping);
    QVERIFY(a.cdAlphaRe.x == b.cdAlphaRe.x);
    QVERIFY(a.cdAlphaRe.y == b.cdAlphaRe.y);
    QVERIFY(a.cdAlphaRe.z == b.cdAlphaRe.z);
    QVERIFY(a.cnAlpha.y == b.cnAlpha.y);
    QVERIFY(a.cp.y == b.cp.y);
    QCOMPARE(a.refLength, b.refLength);
    QCOMPARE(a.refArea, b.refArea);
    QCOMPARE(a.parachutes.size(), b.parachutes.size());
    for (std::size_t i = 0; i < a.parachutes.size(); ++i) {
        QCOMPARE(a.parachutes[i].cdA, b.parachutes[i].cdA);
        QCOMPARE(int(a.parachutes[i].trigger), int(b.parachutes[i].trigger));
        QCOMPARE(a.parachutes[i].altitude, b.parachutes[i].altitude);
    }
}

void compareInputs(const SimulationInput& a, const SimulationInput& b)
{
    QCOMPARE(int(a.function), int(b.function));
    QCOMPARE(a.shortData, b.shortData);
    QCOMPARE(a.iterations, b.iterations);
    QCOMPARE(a.timeStamp, b.timeStamp);
    QCOMPARE(a.sc.settings.ballisticFailure, b.sc.settings.ballisticFailure);
    QCOMPARE(a.sc.settings.maxTime, b.sc.settings.maxTime);
    QCOMPARE(a.sc.site.east, b.sc.site.east);
    QCOMPARE(a.sc.site.north, b.sc.site.north);
    QCOMPARE(a.sc.site.altitude, b.sc.site.altitude);
    QCOMPARE(a.sc.site.railLength, b.sc.site.railLength);
    QCOMPARE(a.sc.site.azimuthDeg, b.sc.site.azimuthDeg);
    QCOMPARE(a.sc.site.declinationDeg, b.sc.site.declinationDeg);
    QCOMPARE(int(a.sc.atmosphere.kind), int(b.sc.atmosphere.kind));
    QVERIFY(a.sc.atmosphere.altitude == b.sc.atmosphere.altitude);
    QVERIFY(a.sc.atmosphere.density == b.sc.atmosphere.density);
    QVERIFY(a.sc.atmosphere.temperature == b.sc.atmosphere.temperature);
    QVERIFY(a.sc.wind.altitude == b.sc.wind.altitude);
    QVERIFY(a.sc.wind.east == b.sc.wind.east);
    QVERIFY(a.sc.wind.north == b.sc.wind.north);
    QVERIFY(a.sc.wind.up == b.sc.wind.up);
    QCOMPARE(a.sc.vehicle.stages.size(), b.sc.vehicle.stages.size());
    for (std::size_t i = 0; i < a.sc.vehicle.stages.size(); ++i) {
        const Stage& sa = a.sc.vehicle.stages[i];
        const Stage& sb = b.sc.vehicle.stages[i];
        compareTables(sa.stack, sb.stack);
        if (i + 1 < a.sc.vehicle.stages.size()) {
            compareTables(sa.spent, sb.spent);
            QCOMPARE(sa.separationTime, sb.separationTime);
            QCOMPARE(sa.ignitionDelay, sb.ignitionDelay);
        }
    }
}

// A small but complete body with distinct numbers everywhere.
BodyTables makeBody(const std::string& name, double scale)
{
    BodyTables b;
    b.name = name;
    b.time = {0.0, 0.5, 1.25, 2.0};
    b.thrust = {0.0, 300.0 * scale, 120.5, 0.0};
    b.mass = {4.0 * scale, 3.8 * scale, 3.6 * scale, 3.5 * scale};
    b.ixx = {0.5, 0.49, 0.48, 0.47};
    b.iyy = b.ixx;
    b.izz = {0.002, 0.0019, 0.0018, 0.0017};
    b.ixy = {0.0, 0.0, 0.0, 0.0};
    b.ixz = b.ixy;
    b.iyz = {0.0, 1e-5, 0.0, 0.0};
    b.cg = {0.6, 0.59, 0.58, 0.575};
    b.jetDamping = {0.01, 0.02, 0.01, 0.0};
    b.cdAlphaRe.x = {0.0, 0.1, 0.2};
    b.cdAlphaRe.y = {1e4, 1e5, 1e6};
    b.cdAlphaRe.z = {0.9, 0.5, 0.4, 0.95, 0.55, 0.45, 1.0, 0.6, 0.5};
    b.cnAlpha = Table1D::constant(6.1 * scale);
    b.cp = Table1D::constant(0.8);
    b.refLength = 1.5 * scale;
    b.refArea = 0.0081;
    Parachute drogue{"drogue", 0.3, DeployTrigger::Apogee, 0.0, 0.0};
    Parachute main{"main", 4.2, DeployTrigger::Altitude, 450.0, 0.0};
    Parachute spare{"spare", 1.0, DeployTrigger::Never, 0.0, 0.0};
    b.parachutes = {drogue, main, spare};
    return b;
}

SimulationInput makeTwoStage()
{
    SimulationInput in;
    in.timeStamp = "13-12-2026 05:00:00";
    in.function = CrsFunction::TwoStageMonte;
    in.shortData = false;
    in.iterations = 25;
    in.sc.settings.ballisticFailure = true;
    in.sc.settings.maxTime = 1500.0;
    in.sc.site = LaunchSite{1234.5, -987.25, 120.0, 5.5, 45.0, 7.5};
    in.sc.atmosphere.kind = AtmosphereKind::Table;
    in.sc.atmosphere.altitude = {0.0, 1000.0, 5000.0};
    in.sc.atmosphere.density = {1.225, 1.112, 0.736};
    in.sc.atmosphere.temperature = {288.15, 281.65, 255.65};
    in.sc.wind.altitude = in.sc.atmosphere.altitude;
    in.sc.wind.east = {1.0, -2.5, 3.25};
    in.sc.wind.north = {0.5, 4.0, -1.0};
    in.sc.wind.up = {0.0, 0.0, 0.1};
    Stage booster, upper;
    booster.stack = makeBody("UpperStage", 2.0);
    booster.spent = makeBody("Booster", 0.5);
    booster.separationTime = 2.5;
    booster.ignitionDelay = 0.75;
    upper.stack = makeBody("UpperStage", 1.0);
    in.sc.vehicle.stages = {booster, upper};
    return in;
}

} // namespace

class TestCrsInput : public QObject {
    Q_OBJECT
private slots:
    void readsTheSample()
    {
        const SimulationInput in = readSimulationInput(kData + "SimulationInput.xml");
        QCOMPARE(int(in.function), int(CrsFunction::OneStageMonte));
        QCOMPARE(in.timeStamp, std::string("11-10-2016 10:23:43"));
        QCOMPARE(in.iterations, 3L);
        QVERIFY(in.shortData);
        QVERIFY(!in.sc.settings.ballisticFailure);
        QCOMPARE(in.sc.settings.maxTime, 2000.0);
        QCOMPARE(in.sc.site.railLength, 1.0);
        QCOMPARE(in.sc.site.declinationDeg, 0.0);
        QCOMPARE(in.sc.vehicle.stages.size(), std::size_t(1));
        const BodyTables& b = in.sc.vehicle.stages[0].stack;
        QCOMPARE(b.name, std::string("SingleStage"));
        QCOMPARE(b.time.size(), std::size_t(11));
        QCOMPARE(b.time[1], 0.04);
        QCOMPARE(b.time[10], 3.59);
        QCOMPARE(b.thrust[1], 892.67);
        QCOMPARE(b.mass[0], 6.793910037487626);
        QCOMPARE(b.ixx[2], 0.7557347425109924);
        QCOMPARE(b.izz[0], 0.003219599739354587);
        QCOMPARE(b.ixy[5], 0.0);
        QCOMPARE(b.cg[10], 0.512572663529911);
        QCOMPARE(b.jetDamping[9], 8.685049625452655E-4);
        // intab2: 10 angles of attack x 23 Reynolds numbers, row per angle.
        QCOMPARE(b.cdAlphaRe.x.size(), std::size_t(10));
        QCOMPARE(b.cdAlphaRe.y.size(), std::size_t(23));
        QCOMPARE(b.cdAlphaRe.z.size(), std::size_t(230));
        QCOMPARE(b.cdAlphaRe.x[6], 0.12000000000000001);
        QCOMPARE(b.cdAlphaRe.y[22], 1.0000000921034085E7);
        QCOMPARE(b.cdAlphaRe.z[9], 0.7342236669628146);           // row 1, column 10
        QCOMPARE(b.cdAlphaRe.z[1 * 23 + 10], 0.4608618999305096); // row 2, column 11
        QCOMPARE(b.cdAlphaRe.z[229], 0.0);                        // the sample's final "0."
        QCOMPARE(b.cdAlphaRe.z[228], 0.9);
        QCOMPARE(b.cdAlphaRe.eval(0.0, 100000.00000000004), 0.45278548725295853);
        // intab3 scalars.
        QCOMPARE(b.cnAlpha.size(), std::size_t(1));
        QCOMPARE(b.cnAlpha.eval(0.7), 5.306965241177362);
        QCOMPARE(b.cp.eval(2.0), 0.6959817236802197);
        QCOMPARE(b.refLength, 1.161);
        QCOMPARE(b.refArea, 0.009503317777109124);
        // One canopy, at apogee (code 1e6).
        QCOMPARE(b.parachutes.size(), std::size_t(1));
        QCOMPARE(int(b.parachutes[0].trigger), int(DeployTrigger::Apogee));
        QCOMPARE(b.parachutes[0].cdA, 6.3617251235193315);
        // intab4 as the atmosphere table and the wind profile.
        QCOMPARE(int(in.sc.atmosphere.kind), int(AtmosphereKind::Table));
        QCOMPARE(in.sc.atmosphere.altitude.size(), std::size_t(100));
        QCOMPARE(in.sc.atmosphere.altitude[99], 9900.0);
        QCOMPARE(in.sc.atmosphere.density[0], 1.2208);
        QCOMPARE(in.sc.atmosphere.density[99], 0.2308);
        QCOMPARE(in.sc.atmosphere.temperature[99], 223.65);
        QCOMPARE(in.sc.wind.altitude.size(), std::size_t(100));
        QCOMPARE(in.sc.wind.east.size(), std::size_t(100));
        for (double v : in.sc.wind.north)
            QCOMPARE(v, 0.0);
    }

    void bundledExampleIsTheSample()
    {
        // The example that scripts/run-example.sh flies is the original's sample.
        const SimulationInput a = readSimulationInput(kData + "SimulationInput.xml");
        const SimulationInput b = readSimulationInput(ROCKETSIM_RESOURCES_DIR "/examples/SimulationInput.xml");
        compareInputs(a, b);
    }

    void sampleRoundTrip()
    {
        const SimulationInput a = readSimulationInput(kData + "SimulationInput.xml");
        std::vector<std::string> warnings;
        const std::string text = formatSimulationInput(a, &warnings);
        QVERIFY2(warnings.empty(), warnings.empty() ? "" : warnings[0].c_str());
        const SimulationInput b = parseSimulationInput(text, "roundtrip.xml");
        compareInputs(a, b);
        QCOMPARE(formatSimulationInput(b), text); // stable
    }

    void twoStageRoundTrip()
    {
        QTemporaryDir dir;
        const std::string path = dir.filePath("two.xml").toStdString();
        const SimulationInput a = makeTwoStage();
        const auto warnings = writeSimulationInput(path, a);
        QVERIFY(warnings.empty());
        const SimulationInput b = readSimulationInput(path);
        compareInputs(a, b);
        QCOMPARE(b.sc.vehicle.stages[0].spent.name, std::string("Booster"));
        QCOMPARE(b.sc.vehicle.stages[0].stack.parachutes[1].altitude, 450.0);
        QCOMPARE(int(b.sc.vehicle.stages[1].stack.parachutes[2].trigger), int(DeployTrigger::Never));
        QCOMPARE(b.sc.vehicle.stages[0].separationTime, 2.5);
        QCOMPARE(b.sc.vehicle.stages[0].ignitionDelay, 0.75);
        QVERIFY(!b.shortData);
        QVERIFY(b.sc.settings.ballisticFailure);
        QCOMPARE(b.sc.site.east, 1234.5);
        // The file has the original's three table sets.
        const std::string text = slurp(path);
        QVERIFY(text.find("<INTAB_TR>") != std::string::npos);
        QVERIFY(text.find("<INTAB_US>") != std::string::npos);
        QVERIFY(text.find("<INTAB_BS>") != std::string::npos);
    }

    void allFunctionKinds_data()
    {
        QTest::addColumn<QString>("function");
        QTest::addColumn<int>("stages");
        QTest::addColumn<bool>("monte");
        QTest::newRow("OneStageFlight") << "OneStageFlight" << 1 << false;
        QTest::newRow("OneStageMonte") << "OneStageMonte" << 1 << true;
        QTest::newRow("TwoStageFlight") << "TwoStageFlight" << 2 << false;
        QTest::newRow("TwoStageMonte") << "TwoStageMonte" << 2 << true;
    }
    void allFunctionKinds()
    {
        QFETCH(QString, function);
        QFETCH(int, stages);
        QFETCH(bool, monte);
        const std::string base =
            stages == 1 ? slurp(kData + "SimulationInput.xml") : formatSimulationInput(makeTwoStage());
        const std::string from =
            stages == 1 ? "<Function>OneStageMonte</Function>" : "<Function>TwoStageMonte</Function>";
        const std::string text = replaceOnce(base, from, "<Function>" + function.toStdString() + "</Function>");
        const SimulationInput in = parseSimulationInput(text, "f.xml");
        QCOMPARE(QString(crsFunctionName(in.function)), function);
        QCOMPARE(stageCount(in.function), stages);
        QCOMPARE(isMonteCarlo(in.function), monte);
        QCOMPARE(int(in.sc.vehicle.stages.size()), stages);
    }

    void parachuteCodes()
    {
        std::string text = slurp(kData + "SimulationInput.xml");
        text = replaceOnce(text, "<ParachuteSwitchAltitude>1000000.0;</ParachuteSwitchAltitude>",
            "<ParachuteSwitchAltitude>1000000.0, 750, -1, 2e6;</ParachuteSwitchAltitude>");
        text = replaceOnce(text, "<ParachuteCDxA>6.3617251235193315;</ParachuteCDxA>",
            "<ParachuteCDxA>0.5, 6.36, 2.0, 1.0;</ParachuteCDxA>");
        const SimulationInput in = parseSimulationInput(text, "p.xml");
        const auto& p = in.sc.vehicle.stages[0].stack.parachutes;
        QCOMPARE(p.size(), std::size_t(4));
        QCOMPARE(int(p[0].trigger), int(DeployTrigger::Apogee));
        QCOMPARE(int(p[1].trigger), int(DeployTrigger::Altitude));
        QCOMPARE(p[1].altitude, 750.0);
        QCOMPARE(p[1].cdA, 6.36);
        QCOMPARE(int(p[2].trigger), int(DeployTrigger::Never));
        QCOMPARE(int(p[3].trigger), int(DeployTrigger::Apogee));
        // And back: the codes are written as the original wrote them.
        const std::string out = formatSimulationInput(in);
        QVERIFY(out.find("<ParachuteSwitchAltitude>1000000, 750, -1, 1000000;</ParachuteSwitchAltitude>") !=
            std::string::npos);
    }

    void noCanopies()
    {
        std::string text = slurp(kData + "SimulationInput.xml");
        text = replaceOnce(text, "<ParachuteSwitchAltitude>1000000.0;</ParachuteSwitchAltitude>",
            "<ParachuteSwitchAltitude>;</ParachuteSwitchAltitude>");
        text =
            replaceOnce(text, "<ParachuteCDxA>6.3617251235193315;</ParachuteCDxA>", "<ParachuteCDxA>;</ParachuteCDxA>");
        QVERIFY(parseSimulationInput(text, "p.xml").sc.vehicle.stages[0].stack.parachutes.empty());
    }

    void writerApproximations()
    {
        // A designer-style case: Standard Atmosphere, Mach tables, delayed canopy.
        SimulationInput in;
        Stage s;
        s.stack = makeBody("SingleStage", 1.0);
        s.stack.cdAlphaRe = Table2D{};
        s.stack.cdMach = Table1D({0.0, 1.0}, {0.45, 0.7});
        s.stack.cnAlpha = Table1D({0.0, 2.0}, {8.0, 9.0});
        s.stack.parachutes[0].trigger = DeployTrigger::ApogeeDelay;
        in.sc.vehicle.stages = {s};
        std::vector<std::string> warnings;
        const std::string text = formatSimulationInput(in, &warnings);
        QVERIFY(warnings.size() >= 4);
        const SimulationInput back = parseSimulationInput(text, "d.xml");
        const BodyTables& b = back.sc.vehicle.stages[0].stack;
        QCOMPARE(b.cdAlphaRe.eval(0.0, 1e5), 0.45);
        QCOMPARE(b.cnAlpha.eval(0.0), 8.0);
        QCOMPARE(int(b.parachutes[0].trigger), int(DeployTrigger::Apogee));
        // ISA tabulated: 1.225 kg/m^3 and 288.15 K at sea level, 0.4135 at 10 km is
        // outside the 0..9900 m table; check 5000 m: 0.7364 kg/m^3, 255.65 K.
        QCOMPARE(back.sc.atmosphere.altitude[50], 5000.0);
        QVERIFY(std::abs(back.sc.atmosphere.density[0] - 1.225) < 1e-3);
        QVERIFY(std::abs(back.sc.atmosphere.density[50] - 0.7364) < 1e-3);
        QVERIFY(std::abs(back.sc.atmosphere.temperature[50] - 255.65) < 1e-9);
    }

    void windAndAtmosphereOnDifferentAltitudes()
    {
        // intab4 has one altitude column: both tables are resampled on the union.
        SimulationInput in = makeTwoStage();
        in.sc.wind.altitude = {0.0, 500.0, 5000.0};
        in.sc.wind.east = {0.0, 5.0, 10.0};
        std::vector<std::string> warnings;
        const SimulationInput back = parseSimulationInput(formatSimulationInput(in, &warnings), "u.xml");
        QCOMPARE(warnings.size(), std::size_t(1));
        QCOMPARE(back.sc.wind.altitude, (std::vector<double>{0.0, 500.0, 1000.0, 5000.0}));
        QCOMPARE(back.sc.wind.east[1], 5.0);
        QCOMPARE(back.sc.wind.east[2], 5.0 + 5.0 * 500.0 / 4500.0);             // interpolated wind at 1000 m
        QCOMPARE(back.sc.atmosphere.density[1], 1.225 + (1.112 - 1.225) * 0.5); // interpolated density at 500 m
        QCOMPARE(back.sc.atmosphere.temperature[3], 255.65);
    }

    void motorFiles()
    {
        const QStringList files = QDir(QString::fromStdString(kData + "Motors")).entryList({"*.xml"});
        QCOMPARE(files.size(), 10);
        for (const QString& f : files) {
            const MotorCurve m = readMotorXml(kData + "Motors/" + f.toStdString());
            QVERIFY(!m.name.empty());
            QVERIFY(m.length > 0.0 && m.diameter > 0.0);
            QVERIFY(m.loadedMass > m.dryMass);
            QCOMPARE(m.time.size(), m.thrust.size());
            QVERIFY(m.time.size() >= 2);
            QCOMPARE(m.thrust.front(), 0.0);
        }
        const MotorCurve k = readMotorXml(kData + "Motors/cesaroniK570.xml");
        QCOMPARE(k.name, std::string("K570"));
        QCOMPARE(k.length, 0.455);
        QCOMPARE(k.diameter, 0.054);
        QCOMPARE(k.loadedMass, 1.685);
        QCOMPARE(k.dryMass, 0.652);
        QCOMPARE(k.time.size(), std::size_t(11));
        QCOMPARE(k.thrust[1], 892.67);
        QCOMPARE(k.time.back(), 3.59);
        // The sample rocket flies this motor: its intab1 thrust is the curve.
        const SimulationInput in = readSimulationInput(kData + "SimulationInput.xml");
        QVERIFY(in.sc.vehicle.stages[0].stack.thrust == k.thrust);
        QCOMPARE(readMotorXml(kData + "Motors/AerotechN2000W.xml").name, std::string("N2000W"));
    }
};

QTEST_GUILESS_MAIN(TestCrsInput)
#include "test_crs_input.moc"
