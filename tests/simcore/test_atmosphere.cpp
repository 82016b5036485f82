// The US Standard Atmosphere 1976 against the published tables, the
// tabulated atmosphere, gravity and the wind model.
#include <QtTest>

#include <cmath>

#include "simcore/flight/models.h"

using namespace simcore;

namespace {

struct Ref {
    double z; // geometric altitude, m
    double t, p, rho;
};

// U.S. Standard Atmosphere 1976 (NOAA/NASA/USAF), Table I (geometric
// altitude, SI units).
const Ref kTableI[] = {
    {0.0, 288.150, 1.01325e5, 1.2250},
    {5000.0, 255.676, 5.4048e4, 7.3643e-1},
    {10000.0, 223.252, 2.6500e4, 4.1351e-1},
    {11000.0, 216.774, 2.2700e4, 3.6480e-1},
    {20000.0, 216.650, 5.5293e3, 8.8910e-2},
    {30000.0, 226.509, 1.1970e3, 1.8410e-2},
    {32000.0, 228.490, 8.8906e2, 1.3555e-2},
    {50000.0, 270.650, 7.9779e1, 1.0269e-3},
    {70000.0, 219.585, 5.2209e0, 8.2829e-5},
    {80000.0, 198.639, 1.0524e0, 1.8458e-5},
    {86000.0, 186.870, 3.7338e-1, 6.958e-6},
};

// The standard's defining layer table: base of each layer at the
// geopotential altitude H (m') (and 5 km'), with molecular-scale
// temperature, pressure and density.
const Ref kLayerBases[] = {
    {0.0, 288.15, 101325.0, 1.2250},
    {5000.0, 255.65, 54019.9, 0.73612},
    {11000.0, 216.65, 22632.1, 0.36392},
    {20000.0, 216.65, 5474.89, 0.088035},
    {32000.0, 228.65, 868.019, 0.013225},
    {47000.0, 270.65, 110.906, 1.4275e-3},
    {51000.0, 270.65, 66.9389, 8.6160e-4},
    {71000.0, 214.65, 3.95642, 6.4211e-5},
};

double rel(double a, double b) { return std::abs(a - b) / std::abs(b); }

} // namespace

class TestAtmosphere : public QObject {
    Q_OBJECT
private slots:
    void us1976GeometricTable()
    {
        for (const Ref& r : kTableI) {
            const AtmosphereState s = standardAtmosphere1976(r.z);
            const QString at = QString("z = %1 m").arg(r.z);
            QVERIFY2(std::abs(s.temperature - r.t) < 0.006, qPrintable(at + QString(" T %1").arg(s.temperature)));
            QVERIFY2(rel(s.pressure, r.p) < 1.5e-4, qPrintable(at + QString(" p %1").arg(s.pressure)));
            QVERIFY2(rel(s.density, r.rho) < 1.5e-4, qPrintable(at + QString(" rho %1").arg(s.density)));
        }
    }
    void us1976LayerBases()
    {
        for (const Ref& r : kLayerBases) {
            const double z = kUs1976EarthRadius * r.z / (kUs1976EarthRadius - r.z); // H -> geometric
            QVERIFY(std::abs(geopotentialAltitude(z) - r.z) < 1e-6);
            const AtmosphereState s = standardAtmosphere1976(z);
            const QString at = QString("H = %1 m'").arg(r.z);
            QVERIFY2(std::abs(s.temperature - r.t) < 1e-6, qPrintable(at + QString(" T %1").arg(s.temperature)));
            QVERIFY2(rel(s.pressure, r.p) < 5e-6, qPrintable(at + QString(" p %1").arg(s.pressure, 0, 'g', 9)));
            QVERIFY2(rel(s.density, r.rho) < 1e-4, qPrintable(at + QString(" rho %1").arg(s.density, 0, 'g', 9)));
        }
    }
    void us1976SoundAndViscosity()
    {
        const AtmosphereState s0 = standardAtmosphere1976(0.0);
        QVERIFY(std::abs(s0.speedOfSound - 340.294) < 1e-3);
        QVERIFY(rel(s0.viscosity, 1.7894e-5) < 1e-4);
        const AtmosphereState s11 = standardAtmosphere1976(11000.0);
        QVERIFY(std::abs(s11.speedOfSound - 295.154) < 1e-3);
        // continuous across a layer boundary, monotone density
        double prev = 2.0;
        for (double z = -1000.0; z <= 90000.0; z += 250.0) {
            const AtmosphereState s = standardAtmosphere1976(z);
            QVERIFY(std::isfinite(s.density) && s.density > 0.0 && s.density < prev);
            prev = s.density;
        }
    }
    void tableAtmosphere()
    {
        AtmosphereSpec a;
        a.kind = AtmosphereKind::Table;
        a.altitude = {0.0, 100.0, 1000.0};
        a.density = {1.2, 1.1, 0.5};
        a.temperature = {288.0, 287.0, 280.0};
        AtmosphereModel m(a, 500.0); // the site altitude does not shift a table
        AtmosphereState s = m.at(50.0);
        QCOMPARE(s.density, 1.15);
        QCOMPARE(s.temperature, 287.5);
        QVERIFY(std::abs(s.speedOfSound - std::sqrt(1.4 * 287.05287 * 287.5)) < 1e-12);
        QVERIFY(std::abs(s.pressure - 1.15 * 287.05287 * 287.5) < 1e-9);
        s = m.at(5000.0); // above the top: hold the last level
        QCOMPARE(s.density, 0.5);
        QCOMPARE(s.temperature, 280.0);
        s = m.at(-10.0);
        QCOMPARE(s.density, 1.2);
        // the default is US 1976 from the site's altitude
        AtmosphereSpec d;
        AtmosphereModel us(d, 1000.0);
        QVERIFY(std::abs(us.at(4000.0).density - 0.73643) < 1e-4);
    }
    void gravity()
    {
        QCOMPARE(gravityAt(0.0), 9.80665);
        QVERIFY(std::abs(gravityAt(6371000.0) - 9.80665 / 4.0) < 1e-12);
        QVERIFY(std::abs(gravityAt(10000.0) - 9.80665 * std::pow(6371000.0 / 6381000.0, 2)) < 1e-12);
    }
    void windProfile()
    {
        WindProfile w;
        w.altitude = {0.0, 1000.0};
        w.east = {2.0, 4.0};
        w.north = {-1.0, 1.0};
        w.up = {0.0, 0.5};
        Dispersion d;
        d.windOffsetAltitude = {0.0, 2000.0};
        d.windOffsetEast = {1.0, 3.0};
        d.windOffsetNorth = {0.0, 0.0};
        WindModel m(w, d);
        Eigen::Vector3d v = m.at(500.0);
        QVERIFY((v - Eigen::Vector3d(3.0 + 1.5, 0.0, 0.25)).norm() < 1e-12);
        v = m.at(5000.0); // held above both tops
        QVERIFY((v - Eigen::Vector3d(4.0 + 3.0, 1.0, 0.5)).norm() < 1e-12);
        WindModel none(WindProfile{}, Dispersion{});
        QVERIFY(none.none());
        QCOMPARE(none.at(100.0).norm(), 0.0);
    }
    void compressibility()
    {
        QCOMPARE(originalCompressibility(0.3), 1.0);
        QVERIFY(std::abs(originalCompressibility(0.6) - 1.0 / std::sqrt(1.0 - 0.36)) < 1e-15);
        QVERIFY(std::abs(originalCompressibility(2.0) - 1.0 / 0.6) < 1e-15);
    }
};

QTEST_APPLESS_MAIN(TestAtmosphere)
#include "test_atmosphere.moc"
