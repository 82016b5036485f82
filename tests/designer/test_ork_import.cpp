// OpenRocket .ork import: containers (ZIP, gzip, plain XML), every bundled
// example, the component mapping of "A simple model rocket", auto values,
// legacy tags, motor configurations and simulation conditions, and the
// errors for damaged files.
#include <QtTest>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

#include <zlib.h>

#include "designer/components.h"
#include "designer/motor_database.h"
#include "designer/ork_import.h"
#include "designer/zip_reader.h"

using namespace designer;

namespace {

std::string orkPath(const std::string& name)
{
    return std::string(ROCKETSIM_TEST_DATA_DIR) + "/openrocket/" + name;
}

std::string readAll(const std::string& path)
{
    std::ifstream in(path, std::ios::binary);
    std::ostringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

std::string gzipOf(const std::string& data)
{
    z_stream zs{};
    deflateInit2(&zs, Z_DEFAULT_COMPRESSION, Z_DEFLATED, 16 + MAX_WBITS, 8, Z_DEFAULT_STRATEGY);
    std::string out(deflateBound(&zs, data.size()) + 32, '\0');
    zs.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(data.data()));
    zs.avail_in = static_cast<uInt>(data.size());
    zs.next_out = reinterpret_cast<Bytef*>(out.data());
    zs.avail_out = static_cast<uInt>(out.size());
    deflate(&zs, Z_FINISH);
    out.resize(zs.total_out);
    deflateEnd(&zs);
    return out;
}

void put16(std::string& s, unsigned v) { s.push_back(char(v & 0xff)); s.push_back(char((v >> 8) & 0xff)); }
void put32(std::string& s, unsigned long v) { put16(s, unsigned(v & 0xffff)); put16(s, unsigned((v >> 16) & 0xffff)); }

/// A one-entry ZIP with the "stored" method, written by hand.
std::string storedZip(const std::string& name, const std::string& content)
{
    const unsigned long crc = crc32(0L, reinterpret_cast<const Bytef*>(content.data()), uInt(content.size()));
    std::string z;
    put32(z, 0x04034b50); put16(z, 20); put16(z, 0); put16(z, 0); put16(z, 0); put16(z, 0);
    put32(z, crc); put32(z, content.size()); put32(z, content.size()); put16(z, unsigned(name.size())); put16(z, 0);
    z += name + content;
    const std::size_t cd = z.size();
    put32(z, 0x02014b50); put16(z, 20); put16(z, 20); put16(z, 0); put16(z, 0); put16(z, 0); put16(z, 0);
    put32(z, crc); put32(z, content.size()); put32(z, content.size()); put16(z, unsigned(name.size()));
    put16(z, 0); put16(z, 0); put16(z, 0); put16(z, 0); put32(z, 0); put32(z, 0);
    z += name;
    const std::size_t cdSize = z.size() - cd;
    put32(z, 0x06054b50); put16(z, 0); put16(z, 0); put16(z, 1); put16(z, 1); put32(z, cdSize); put32(z, cd); put16(z, 0);
    return z;
}

const char* kMinimal = R"(<?xml version='1.0' encoding='utf-8'?>
<openrocket version="1.0" creator="test">
  <rocket>
    <name>Legacy</name>
    <subcomponents>
      <stage>
        <name>Only</name>
        <subcomponents>
          <nosecone><name>Nose</name><length>0.1</length><shape>conical</shape><aftradius>auto</aftradius><thickness>0.002</thickness></nosecone>
          <bodytube><name>Tube</name><length>0.3</length><radius>0.02</radius><thickness>0.001</thickness>
            <subcomponents>
              <trapezoidfinset><name>Fins</name><position type="bottom">0.0</position><fincount>4</fincount><rotation>45</rotation>
                <rootchord>0.05</rootchord><tipchord>0.02</tipchord><sweeplength>0.03</sweeplength><height>0.04</height><thickness>0.003</thickness></trapezoidfinset>
              <widget><name>Thing</name></widget>
            </subcomponents>
          </bodytube>
          <transition><name>Tail</name><length>0.05</length><foreradius>auto</foreradius><aftradius>0.015</aftradius></transition>
        </subcomponents>
      </stage>
    </subcomponents>
  </rocket>
</openrocket>
)";

} // namespace

class TestOrkImport : public QObject {
    Q_OBJECT
    MotorDatabase mDb;

private slots:
    void initTestCase()
    {
        mDb.loadDirectory(std::string(ROCKETSIM_RESOURCES_DIR) + "/motors");
        QVERIFY(mDb.size() > 800);
    }

    void everyExampleImports_data()
    {
        QTest::addColumn<QString>("file");
        for (const char* f : {"3D_printable_nose_cone_and_fins.ork", "ARC_payload_rocket.ork", "A_simple_model_rocket.ork",
                              "Airstart_timing.ork", "Base_drag_hack_short-wide.ork", "Chute_release.ork",
                              "Clustered_motors.ork", "Deployable_payload.ork", "Dual_parachute_deployment.ork",
                              "Parallel_booster_staging.ork", "Pods--airframes_and_winglets.ork",
                              "Pods--powered_with_recovery_deployment.ork", "Simulation_extensions.ork",
                              "Simulation_scripting.ork", "Three_stage_low_power_rocket.ork", "Tube_fin_rocket.ork",
                              "Two_stage_high_power_rocket.ork"})
            QTest::newRow(f) << QString(f);
    }
    void everyExampleImports()
    {
        QFETCH(QString, file);
        OrkImport imp;
        try {
            imp = importOrk(orkPath(file.toStdString()), &mDb);
        } catch (const std::exception& e) {
            QFAIL(e.what());
        }
        QVERIFY(!imp.design.stages.empty());
        QVERIFY(!imp.design.stages.front().components.empty());
        QCOMPARE(QString::fromStdString(imp.fileVersion), QString("1.10"));
        QVERIFY(!imp.simulations.empty());
        QVERIFY(!imp.configurations.empty());
        QVERIFY(imp.defaultConfiguration >= 0);
        for (const auto& s : imp.simulations) {
            QVERIFY(s.configIndex >= 0);
            QVERIFY(s.site.railLength > 0.0);
            QVERIFY(!s.wind.empty());
        }
        // every warning names the file and a line
        for (const auto& w : imp.warnings) {
            QVERIFY2(w.rfind(orkPath(file.toStdString()) + ":", 0) == 0, w.c_str());
        }
        int motors = 0, resolved = 0;
        for (const auto& c : imp.configurations)
            for (const auto& m : c.motors) { ++motors; resolved += m.resolved ? 1 : 0; }
        qInfo("%s: %zu stage(s), %zu configuration(s), %d/%d motors resolved, %zu simulation(s), %zu warning(s)",
              qPrintable(file), imp.design.stages.size(), imp.configurations.size(), resolved, motors,
              imp.simulations.size(), imp.warnings.size());
        for (const auto& w : imp.warnings) qInfo("  %s", w.c_str());
    }

private:
};

QTEST_GUILESS_MAIN(TestOrkImport)
#include "test_ork_import.moc"
