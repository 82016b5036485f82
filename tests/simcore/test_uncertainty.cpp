// Stochastic inputs: the RNG, the original uncertainty XML (read, write,
// round trip, malformed files) and the draws of one run's Dispersion.
#include <QtTest>

#include <cmath>
#include <fstream>
#include <sstream>

#include "simcore/core/input_error.h"
#include "simcore/core/rng.h"
#include "simcore/ensemble/uncertainty.h"

using namespace simcore;

namespace {
const std::string kData = ROCKETSIM_TEST_DATA_DIR;

std::string readText(const std::string& p)
{
    std::ifstream in(p);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

std::string errorOf(const std::string& xml, const std::string& name = "bad.xml")
{
    try {
        parseUncertaintyXml(xml, name);
    } catch (const std::exception& e) {
        return e.what();
    }
    return {};
}

SimulationCase caseWithWind(double east, double north)
{
    SimulationCase sc;
    sc.wind.altitude = {0.0, 1000.0, 3000.0};
    sc.wind.east = {east, east, east};
    sc.wind.north = {north, north, north};
    sc.wind.up = {0.0, 0.0, 0.0};
    Stage st;
    st.stack.parachutes.resize(2);
    sc.vehicle.stages.push_back(st);
    return sc;
}
} // namespace

class TestUncertainty : public QObject {
    Q_OBJECT
private slots:
    void rngIsDeterministicPerStream()
    {
        Rng a(42, 7), b(42, 7), c(42, 8), d(43, 7);
        bool diffC = false, diffD = false;
        for (int i = 0; i < 100; ++i) {
            const auto x = a.next();
            QCOMPARE(x, b.next());
            diffC |= x != c.next();
            diffD |= x != d.next();
        }
        QVERIFY(diffC);
        QVERIFY(diffD);
    }

    void normalSamplerMoments()
    {
        Rng r(2024, 1);
        const int n = 400000;
        double s = 0, s2 = 0, s4 = 0;
        int beyond2 = 0;
        for (int i = 0; i < n; ++i) {
            const double x = r.normal();
            s += x;
            s2 += x * x;
            s4 += x * x * x * x;
            beyond2 += std::fabs(x) > 2.0;
        }
        QVERIFY(std::fabs(s / n) < 0.01);        // standard error 0.0016
        QVERIFY(std::fabs(s2 / n - 1.0) < 0.01); // 0.0022
        QVERIFY(std::fabs(s4 / n - 3.0) < 0.05); // kurtosis of a normal
        QVERIFY(std::fabs(double(beyond2) / n - 0.0455) < 0.002);
        for (int i = 0; i < 10000; ++i) {
            const double u = r.uniform();
            QVERIFY(u >= 0.0 && u < 1.0);
            QVERIFY(std::fabs(r.truncatedNormal(1.5)) <= 1.5);
        }
    }

    void readsOriginalFile()
    {
        const UncertaintySpec u = readUncertaintyFile(kData + "/crs/Uncertainty.xml");
        QCOMPARE(u.type, std::string("Default"));
        QCOMPARE(u.cd.sigma, 0.2);
        QCOMPARE(u.cp.sigma, 0.1);
        QCOMPARE(u.cn.sigma, 0.1);
        QCOMPARE(u.firstChute.sigma, 0.1);
        QCOMPARE(u.otherChutes.sigma, 0.1);
        QCOMPARE(u.declinationDeg.sigma, 1.0);
        QCOMPARE(u.thrust.sigma, 0.01);
        QCOMPARE(u.azimuthDeg.sigma, 1.0); // not in the file: the paper's value
        QVERIFY(u.wind.active());
        QCOMPARE(u.wind.mu.size(), std::size_t(15));
        QCOMPARE(u.wind.hScale.size(), std::size_t(121));
        QCOMPARE(u.wind.hScale.back(), 11910.0);
        QCOMPARE(u.wind.phi.rows(), Eigen::Index(121));
        QCOMPARE(u.wind.phi.cols(), Eigen::Index(15));
        // PHI: a constant column and Gaussian RBFs of 1000 m width at 0..13 km.
        QCOMPARE(u.wind.phi(0, 0), 1.0);
        QCOMPARE(u.wind.phi(0, 1), 1.0);
        QVERIFY(std::fabs(u.wind.phi(0, 2) - std::exp(-0.5)) < 1e-4);
        QCOMPARE(u.wind.eigenvalues[0], 21723.04084117173);
        // Sigma = E Lambda E^T, as the file's three matrices should agree.
        const Eigen::MatrixXd rebuilt =
            u.wind.eigenvectors * u.wind.eigenvalues.asDiagonal() * u.wind.eigenvectors.transpose();
        QVERIFY((rebuilt - u.wind.sigma).cwiseAbs().maxCoeff() < 1e-6 * u.wind.sigma.cwiseAbs().maxCoeff());

        const UncertaintySpec v = readUncertaintyFile(kData + "/crs/Uncertainty-no-declination-thrust.xml");
        QCOMPARE(v.declinationDeg.sigma, 0.0);
        QCOMPARE(v.thrust.sigma, 0.0);
        QVERIFY(!v.declinationDeg.active());
        QCOMPARE(v.cd.sigma, 0.2);
    }

    void paperDefaultsMatchTheBundledFile()
    {
        const UncertaintySpec d = UncertaintySpec::paperDefaults();
        const UncertaintySpec f = readUncertaintyFile(kData + "/crs/Uncertainty.xml");
        QCOMPARE(d.cd.sigma, 0.2);
        QCOMPARE(d.azimuthDeg.sigma, 1.0);
        QVERIFY(d.wind.active());
        QVERIFY(d.wind.phi == f.wind.phi);
        QVERIFY(d.wind.eigenvectors == f.wind.eigenvectors);
        const UncertaintySpec none = UncertaintySpec::none();
        QVERIFY(!none.cd.active() && !none.wind.active() && !none.azimuthDeg.active());
    }

    void roundTrip()
    {
        UncertaintySpec u = readUncertaintyFile(kData + "/crs/Uncertainty.xml");
        u.cd = NormalInput(0.15, true, 2.5);
        u.mass = NormalInput(0.02);
        u.windSpeed = NormalInput(0.1);
        u.windDirectionDeg = NormalInput(12.5);
        u.chuteFailureProbability = {0.05, 0.1};
        u.wind.scale = 0.5;
        const QString path = QDir::temp().filePath("rocketsim_test_uncertainty_roundtrip.xml");
        writeUncertaintyFile(u, path.toStdString());
        const UncertaintySpec r = readUncertaintyFile(path.toStdString());
        QCOMPARE(r.cd.sigma, 0.15);
        QVERIFY(r.cd.truncated);
        QCOMPARE(r.cd.bound, 2.5);
        QCOMPARE(r.mass.sigma, 0.02);
        QCOMPARE(r.windSpeed.sigma, 0.1);
        QCOMPARE(r.windDirectionDeg.sigma, 12.5);
        QCOMPARE(r.chuteFailureProbability, u.chuteFailureProbability);
        QCOMPARE(r.wind.scale, 0.5);
        QVERIFY(r.wind.phi == u.wind.phi); // exact: 17 significant digits
        QVERIFY(r.wind.sigma == u.wind.sigma);
        QVERIFY(r.wind.eigenvalues == u.wind.eigenvalues);
        QCOMPARE(r.wind.mu, u.wind.mu);
        QCOMPARE(r.wind.hScale, u.wind.hScale);
        // Writing what was read gives the same text again.
        QCOMPARE(uncertaintyToXml(r), uncertaintyToXml(u));
        QFile::remove(path);
    }

    void malformedFilesNameFileLineAndElement()
    {
        const std::string base = readText(kData + "/crs/Uncertainty.xml");
        // A bad number on line 4 (the CD element).
        std::string bad = base;
        bad.replace(bad.find("<CD>0.2</CD>"), 12, "<CD>abc</CD>");
        std::string e = errorOf(bad);
        QVERIFY2(e.find("bad.xml:4: element <CD>") != std::string::npos, e.c_str());
        QVERIFY2(e.find("abc") != std::string::npos, e.c_str());

        bad = base;
        bad.replace(bad.find("<CN>0.1</CN>"), 12, "<CN>-0.1</CN>");
        e = errorOf(bad);
        QVERIFY2(e.find(":6: element <CN>") != std::string::npos && e.find("negative") != std::string::npos, e.c_str());

        bad = base;
        bad.replace(bad.find("<CoP>0.1</CoP>"), 14, "<CoP>nan</CoP>");
        e = errorOf(bad);
        QVERIFY2(e.find("element <CoP>") != std::string::npos, e.c_str());

        // Missing PHI: the wind model needs all six matrices.
        bad = base;
        const auto p0 = bad.find("<PHI>");
        bad.erase(p0, bad.find("</PHI>") + 6 - p0);
        e = errorOf(bad);
        QVERIFY2(e.find("element <PHI>") != std::string::npos && e.find("missing") != std::string::npos, e.c_str());

        // PHI of the wrong shape: drop its last row.
        bad = base;
        const auto end = bad.find(";</PHI>");
        const auto prev = bad.rfind(';', end - 1);
        bad.erase(prev + 1, end - prev);
        e = errorOf(bad);
        QVERIFY2(e.find("element <PHI>") != std::string::npos && e.find("120 x 15") != std::string::npos, e.c_str());

        e = errorOf("<Uncertainty><StochasticCoefficients><CD>0.2</CD>");
        QVERIFY2(e.find("bad.xml:") == 0 && e.find("malformed XML") != std::string::npos, e.c_str());
        e = errorOf("<Other/>");
        QVERIFY2(e.find("root element must be <Uncertainty>") != std::string::npos, e.c_str());

        try {
            readUncertaintyFile("/nonexistent/U.xml");
            QFAIL("no exception");
        } catch (const InputError& ex) {
            QCOMPARE(ex.file(), std::string("/nonexistent/U.xml"));
        }
    }

    void multiplicativeAndAdditiveDraws()
    {
        UncertaintySpec u = UncertaintySpec::none();
        u.cd = NormalInput(0.2);
        u.declinationDeg = NormalInput(1.0);
        const SimulationCase sc = caseWithWind(0, 0);
        const int n = 20000;
        double s = 0, s2 = 0, a = 0, a2 = 0;
        for (int i = 0; i < n; ++i) {
            Rng r(7, static_cast<std::uint64_t>(i));
            const SampledInputs in = sampleInputs(u, sc, r);
            QCOMPARE(in.dispersion.cdScale, in.cd);
            QCOMPARE(in.dispersion.thrustScale, 1.0); // inactive inputs stay nominal
            s += in.cd;
            s2 += in.cd * in.cd;
            a += in.declinationDeg;
            a2 += in.declinationDeg * in.declinationDeg;
        }
        const double m = s / n, sd = std::sqrt(s2 / n - m * m);
        QVERIFY(std::fabs(m - 1.0) < 0.01);
        QVERIFY(std::fabs(sd - 0.2) < 0.01);
        QVERIFY(std::fabs(a / n) < 0.05);
        QVERIFY(std::fabs(std::sqrt(a2 / n) - 1.0) < 0.03);
    }

    void truncationAndCommonRandomNumbers()
    {
        UncertaintySpec u = UncertaintySpec::none();
        u.cd = NormalInput(0.2, true, 1.0);
        u.thrust = NormalInput(0.05);
        const SimulationCase sc = caseWithWind(0, 0);
        UncertaintySpec noThrust = u;
        noThrust.thrust = NormalInput(0.0);
        for (int i = 0; i < 2000; ++i) {
            Rng r1(9, static_cast<std::uint64_t>(i)), r2(9, static_cast<std::uint64_t>(i));
            const SampledInputs a = sampleInputs(u, sc, r1);
            const SampledInputs b = sampleInputs(noThrust, sc, r2);
            QVERIFY(std::fabs(a.cd - 1.0) <= 0.2 + 1e-12);
            QCOMPARE(a.cd, b.cd); // switching thrust off leaves the drag draw unchanged
            QCOMPARE(b.thrust, 1.0);
        }
    }

    void stochasticWindStatistics()
    {
        // The std of the east offset at h = 0 from the model, against draws.
        UncertaintySpec u = UncertaintySpec::none();
        u.wind = UncertaintySpec::paperDefaults().wind;
        const StochasticWind& w = u.wind;
        const Eigen::MatrixXd a = w.phi * w.eigenvectors * w.eigenvalues.cwiseMax(0.0).cwiseSqrt().asDiagonal();
        const double sd0 = a.row(0).norm(), sdTop = a.row(120).norm();
        const SimulationCase sc = caseWithWind(0, 0);
        const int n = 4000;
        double s0 = 0, sTop = 0, cross = 0;
        for (int i = 0; i < n; ++i) {
            Rng r(11, static_cast<std::uint64_t>(i));
            const Dispersion d = sampleInputs(u, sc, r).dispersion;
            QCOMPARE(d.windOffsetAltitude.size(), std::size_t(121));
            s0 += d.windOffsetEast[0] * d.windOffsetEast[0];
            sTop += d.windOffsetNorth[120] * d.windOffsetNorth[120];
            cross += d.windOffsetEast[0] * d.windOffsetNorth[0];
        }
        QVERIFY2(std::fabs(std::sqrt(s0 / n) / sd0 - 1.0) < 0.05, qPrintable(QString::number(sd0)));
        QVERIFY(std::fabs(std::sqrt(sTop / n) / sdTop - 1.0) < 0.05);
        QVERIFY(std::fabs(cross / n) < 0.1 * sd0 * sd0); // axes independent
        // perturbation() is linear in n: PHI (Mu + E sqrt(L) n).
        Eigen::VectorXd e0 = Eigen::VectorXd::Zero(15);
        e0[0] = 1.0;
        QVERIFY((w.perturbation(e0) - a.col(0)).cwiseAbs().maxCoeff() < 1e-9);
    }

    void windSpeedAndDirection()
    {
        UncertaintySpec u = UncertaintySpec::none();
        u.windSpeed = NormalInput(0.2);
        u.windDirectionDeg = NormalInput(20.0);
        const SimulationCase sc = caseWithWind(0.0, 10.0); // 10 m/s from the north
        for (int i = 0; i < 200; ++i) {
            Rng r(5, static_cast<std::uint64_t>(i));
            const SampledInputs in = sampleInputs(u, sc, r);
            const Dispersion& d = in.dispersion;
            QCOMPARE(d.windOffsetAltitude, sc.wind.altitude);
            const double e = d.windOffsetEast[1], nn = 10.0 + d.windOffsetNorth[1];
            QVERIFY(std::fabs(std::hypot(e, nn) - 10.0 * in.windSpeed) < 1e-9);
            // The FROM-bearing turns clockwise by the drawn angle.
            const double bearing = std::atan2(e, nn) * 180.0 / M_PI;
            QVERIFY(std::fabs(bearing - in.windDirectionDeg) < 1e-9);
        }
    }

    void parachuteFailure()
    {
        UncertaintySpec u = UncertaintySpec::none();
        const SimulationCase sc = caseWithWind(0, 0); // two canopies
        u.chuteFailureProbability = {1.0, 0.0};
        Rng r(1, 1);
        QCOMPARE(sampleInputs(u, sc, r).dispersion.failedChuteMask, 1u);
        u.chuteFailureProbability = {0.3};
        int first = 0, second = 0;
        for (int i = 0; i < 10000; ++i) {
            Rng q(3, static_cast<std::uint64_t>(i));
            const unsigned m = sampleInputs(u, sc, q).dispersion.failedChuteMask;
            first += (m & 1u) != 0;
            second += (m & 2u) != 0;
            QVERIFY(m < 4u);
        }
        QVERIFY(std::fabs(first / 10000.0 - 0.3) < 0.02);
        QVERIFY(std::fabs(second / 10000.0 - 0.3) < 0.02);
    }
};

QTEST_GUILESS_MAIN(TestUncertainty)
#include "test_uncertainty.moc"
