// RASAero II .CDX1: every example opens, units, the stacks' weights and
// CGs reproduced, flight, export -> import gives back the same design, errors.
#include <QtTest>

#include <cmath>
#include <string>

#include "designer/formats/open_input.h"
#include "designer/formats/rasaero.h"
#include "designer/physics/geometry.h"
#include "designer/physics/mass.h"
#include "designer/physics/vehicle_tables.h"
#include "simcore/flight/flight.h"

using namespace designer;

namespace {

std::string cdx(const std::string& n) { return std::string(ROCKETSIM_TEST_DATA_DIR) + "/rasaero/" + n; }

MassProperties stackMass(const Rocket& r, int bottom)
{
    StageSelection sel;
    sel.bottomStage = bottom;
    MassProperties m = structureMass(r, sel).total;
    m += motorMass(placedMotors(r, sel), -1.0);
    return m;
}

void compareOutline(const Rocket& a, const Rocket& b)
{
    QCOMPARE(a.stages.size(), b.stages.size());
    for (std::size_t s = 0; s < a.stages.size(); ++s) {
        QCOMPARE(a.stages[s].components.size(), b.stages[s].components.size());
        for (std::size_t i = 0; i < a.stages[s].components.size(); ++i) {
            const Component &x = a.stages[s].components[i], &y = b.stages[s].components[i];
            QCOMPARE(x.kind(), y.kind());
            QVERIFY(std::abs(componentLength(x) - componentLength(y)) < 1e-9);
            QVERIFY(std::abs(foreRadius(x) - foreRadius(y)) < 1e-9);
            QVERIFY(std::abs(aftRadius(x) - aftRadius(y)) < 1e-9);
            int finsX = 0, finsY = 0;
            for (const Component& k : x.children)
                finsX += isFinSet(k.kind());
            for (const Component& k : y.children)
                finsY += isFinSet(k.kind());
            QCOMPARE(finsX, finsY);
        }
    }
    QVERIFY(std::abs(liftoffSummary(a).cp - liftoffSummary(b).cp) < 1e-6);
}

} // namespace

class TestRasAero : public QObject {
    Q_OBJECT
private slots:
    void everyExampleOpens()
    {
        for (const char* f : {"Complex.Two-Stage.CDX1", "Show-off.CDX1", "Three-stage_rocket.CDX1"}) {
            const ForeignImport imp = importRasAero(cdx(f));
            QVERIFY2(!imp.design.stages.empty(), f);
            QCOMPARE(imp.format, std::string("RASAero II"));
        }
        QCOMPARE(importRasAero(cdx("Three-stage_rocket.CDX1")).design.stages.size(), std::size_t(3));
    }

    void unitsOfTheLaunchSiteAndParts()
    {
        const ForeignImport imp = importRasAero(cdx("Three-stage_rocket.CDX1"));
        QVERIFY(std::abs(imp.site.altitude - 3750 * 0.3048) < 1e-9); // ft
        QVERIFY(std::abs(imp.site.railLength - 12 * 0.3048) < 1e-9);
        QVERIFY(std::abs(imp.site.declinationDeg - 7.64) < 1e-12);
        const NoseCone* n = imp.design.stages[0].components[0].as<NoseCone>();
        QVERIFY(n);
        QVERIFY(std::abs(n->length - 3.937 * 0.0254) < 1e-12); // in
        QVERIFY(std::abs(n->baseRadius - 0.984 * 0.0254 / 2) < 1e-12);
        QCOMPARE(n->shape, NoseShape::Ogive);
        // Fin Location 1.969 in = chord: the fins end at the tube's aft end.
        const Component& tube = imp.design.stages[0].components[1];
        QCOMPARE(tube.children.front().placement.method, AxialMethod::Bottom);
        QVERIFY(std::abs(tube.children.front().placement.offset) < 1e-12);
    }

    // Complex two-stage, simulation 1: sustainer 4.06 lb at 35.96 in with a
    // J90W, the stack 5.64 lb at 43.06 in with an I170G below.
    void stackWeightsAndCgsAreRasAeros()
    {
        const ForeignImport imp = importRasAero(cdx("Complex.Two-Stage.CDX1"));
        QVERIFY(imp.missingMotors.empty());
        const Rocket& r = imp.design;
        QCOMPARE(r.stages.size(), std::size_t(2));
        const MassProperties top = stackMass(r, 0), all = stackMass(r, 1);
        QVERIFY2(std::abs(top.mass - 4.06 * 0.45359237) < 1e-9, std::to_string(top.mass).c_str());
        QVERIFY2(std::abs(top.cg - 35.96 * 0.0254) < 1e-9, std::to_string(top.cg).c_str());
        QVERIFY2(std::abs(all.mass - 5.64 * 0.45359237) < 1e-9, std::to_string(all.mass).c_str());
        QVERIFY2(std::abs(all.cg - 43.06 * 0.0254) < 1e-9, std::to_string(all.cg).c_str());
    }

    // RASAero: 4352 ft. Ours within 35 %: RASAero's drag is its own
    // (measured-data fits); the difference is discussed in the docs.
    void complexTwoStageFlies()
    {
        const ForeignImport imp = importRasAero(cdx("Complex.Two-Stage.CDX1"));
        const simcore::FlightResult res =
            simcore::simulateFlight(openInput(cdx("Complex.Two-Stage.CDX1")).project.flightCase(-1, nullptr));
        const double ref = imp.simulations.front().maxAltitude;
        QVERIFY(std::abs(ref - 4351.988 * 0.3048) < 1e-6);
        QVERIFY2(std::abs(res.summary.apogee - ref) < 0.35 * ref, std::to_string(res.summary.apogee).c_str());
    }

    void exportThenImportIsTheSameDesign()
    {
        for (const char* f : {"Complex.Two-Stage.CDX1", "Three-stage_rocket.CDX1"}) {
            const ForeignImport a = importRasAero(cdx(f));
            RasAeroExportOptions opt;
            opt.site = a.site;
            opt.windSpeed = a.windSpeed;
            const std::string doc = rasAeroDocument(a.design, opt);
            const ForeignImport b = importRasAeroData(doc, "roundtrip.CDX1");
            compareOutline(a.design, b.design);
            for (int s = 0; s < static_cast<int>(a.design.stages.size()); ++s) {
                const MassProperties ma = stackMass(a.design, s), mb = stackMass(b.design, s);
                QVERIFY(std::abs(ma.mass - mb.mass) < 1e-6 * std::max(1.0, ma.mass));
                QVERIFY(std::abs(ma.cg - mb.cg) < 1e-6);
            }
            QVERIFY(std::abs(a.site.railLength - b.site.railLength) < 1e-9);
            QVERIFY(std::abs(a.site.altitude - b.site.altitude) < 1e-6);
            // A fixed point: writing the re-imported design gives the same text.
            QCOMPARE(rasAeroDocument(b.design, opt), doc);
        }
    }

    void saveIsAtomicAndReadable()
    {
        QTemporaryDir dir;
        const std::string path = dir.filePath("x.CDX1").toStdString();
        const ForeignImport a = importRasAero(cdx("Complex.Two-Stage.CDX1"));
        saveRasAero(path, a.design, RasAeroExportOptions{});
        compareOutline(a.design, importRasAero(path).design);
        QVERIFY_THROWS_EXCEPTION(std::runtime_error,
            saveRasAero(dir.filePath("missing/dir/x.CDX1").toStdString(), a.design, RasAeroExportOptions{}));
    }

    void errorsNameFileLineElement()
    {
        try {
            importRasAeroData("<RASAeroDocument>\n<RocketDesign>\n", "bad.CDX1");
            QFAIL("no error for truncated XML");
        } catch (const ForeignFileError& e) {
            QVERIFY(std::string(e.what()).rfind("bad.CDX1:", 0) == 0);
        }
        const std::string doc = "<RASAeroDocument>\n<RocketDesign>\n<NoseCone>\n<Length>12</Length>\n"
                                "<Diameter>-3</Diameter>\n</NoseCone>\n</RocketDesign>\n</RASAeroDocument>\n";
        try {
            importRasAeroData(doc, "neg.CDX1");
            QFAIL("no error for a negative diameter");
        } catch (const ForeignFileError& e) {
            QCOMPARE(e.line(), 5);
            QCOMPARE(std::string(e.what()), std::string("neg.CDX1:5: <Diameter>: negative value -3"));
        }
        const std::string finCan = "<RASAeroDocument>\n<RocketDesign>\n<NoseCone><Length>1</Length></NoseCone>\n"
                                   "<FinCan>\n<Length>1</Length>\n</FinCan>\n</RocketDesign>\n</RASAeroDocument>\n";
        try {
            importRasAeroData(finCan, "fc.CDX1");
            QFAIL("no error for a fin can after a nose cone");
        } catch (const ForeignFileError& e) {
            QCOMPARE(e.line(), 4);
            QCOMPARE(e.element(), std::string("FinCan"));
        }
    }
};

QTEST_GUILESS_MAIN(TestRasAero)
#include "test_rasaero.moc"
