// The built-in material table: the usual materials exist with their
// densities, lookups are case-insensitive and typed, and the mass of a part
// follows its material.
#include <QtTest>

#include "designer/model/components.h"
#include "designer/physics/mass.h"
#include "designer/model/material.h"

using namespace designer;

class TestMaterials : public QObject {
    Q_OBJECT
private slots:
    void usualMaterials_data()
    {
        QTest::addColumn<QString>("name");
        QTest::addColumn<int>("type");
        QTest::addColumn<double>("density");
        QTest::newRow("cardboard") << "Cardboard" << 0 << 680.0;
        QTest::newRow("kraft") << "Kraft phenolic" << 0 << 950.0;
        QTest::newRow("balsa") << "balsa" << 0 << 170.0;
        QTest::newRow("basswood") << "Basswood" << 0 << 500.0;
        QTest::newRow("plywood") << "Birch plywood" << 0 << 630.0;
        QTest::newRow("fibreglass") << "Fiberglass" << 0 << 1850.0;
        QTest::newRow("carbon") << "Carbon fiber" << 0 << 1780.0;
        QTest::newRow("aluminium") << "Aluminium 6061" << 0 << 2700.0;
        QTest::newRow("pla") << "PLA" << 0 << 1250.0;
        QTest::newRow("petg") << "PETG" << 0 << 1270.0;
        QTest::newRow("abs") << "ABS" << 0 << 1050.0;
        QTest::newRow("ripstop") << "Ripstop nylon" << 1 << 0.067;
        QTest::newRow("mylar") << "Mylar" << 1 << 0.021;
        QTest::newRow("polyethylene") << "Polyethylene (thin)" << 1 << 0.015;
        QTest::newRow("kevlar") << "Kevlar (1.6 mm)" << 2 << 0.0023;
    }
    void usualMaterials()
    {
        QFETCH(QString, name);
        QFETCH(int, type);
        QFETCH(double, density);
        const auto m = findMaterial(name.toStdString(), static_cast<MaterialType>(type));
        QVERIFY2(m.has_value(), qPrintable(name));
        QCOMPARE(m->density, density);
    }

    void typedLookupAndNames()
    {
        QVERIFY(!findMaterial("Balsa", MaterialType::Surface).has_value());
        QVERIFY(!findMaterial("Unobtainium", MaterialType::Bulk).has_value());
        QCOMPARE(std::string(materialTypeName(MaterialType::Line)), std::string("line"));
        QVERIFY(materialTypeFromName("surface") == MaterialType::Surface);
        QVERIFY(!materialTypeFromName("plasma").has_value());
        for (const Material& m : builtinMaterials())
            QVERIFY(m.density > 0);
    }

    void massFollowsMaterial()
    {
        Rocket r = makeEmptyRocket();
        Component c = makeComponent(ComponentKind::Parachute);
        auto& p = std::get<Parachute>(c.data);
        p.diameter = 1.0;
        p.lineCount = 8;
        p.lineLength = 1.0;
        c.material = *findMaterial("Ripstop nylon", MaterialType::Surface);
        p.lineMaterial = *findMaterial("Kevlar (1.6 mm)", MaterialType::Line);
        Component tube = makeComponent(ComponentKind::BodyTube);
        tube.material.density = 0;
        tube.children.push_back(c);
        r.stages[0].components.push_back(tube);
        // Canopy pi d^2 / 4 x 0.067 kg/m^2 + 8 lines x 1 m x 0.0023 kg/m.
        const double expected = M_PI / 4 * 0.067 + 8 * 0.0023;
        QVERIFY(std::fabs(structureMass(r).total.mass - expected) < 1e-12);
    }
};

QTEST_GUILESS_MAIN(TestMaterials)
#include "test_materials.moc"
