// The ensemble's distributions and extension inputs: each distribution's
// sample moments against its closed form, correlation recovered through the
// Cholesky factor, a matrix that is not positive definite named by its
// inputs, the paper's eleven draws unmoved by new inputs, the uncertainty
// XML's extension elements, and the motor / recovery / launcher targets
// applied to a run's tables.
#include <QtTest>

#include <cmath>

#include "simcore/core/input_error.h"
#include "simcore/core/rng.h"
#include "simcore/ensemble/distribution.h"
#include "simcore/ensemble/montecarlo.h"
#include "simcore/ensemble/uncertainty.h"
#include "simcore/formats/crs_io.h"

using namespace simcore;

namespace {

struct Moments {
    double mean = 0, var = 0, min = 1e300, max = -1e300;
};

Moments sampleMoments(const Distribution& d, int n, std::uint64_t seed)
{
    Rng r(seed, 7);
    std::vector<double> v(static_cast<std::size_t>(n));
    Moments m;
    for (double& x : v) {
        x = d.fromStandardNormal(r.normal());
        m.mean += x;
        m.min = std::min(m.min, x);
        m.max = std::max(m.max, x);
    }
    m.mean /= n;
    for (double x : v)
        m.var += (x - m.mean) * (x - m.mean);
    m.var /= (n - 1);
    return m;
}

double stdNormalPdf(double x) { return std::exp(-0.5 * x * x) / std::sqrt(2.0 * M_PI); }
double stdNormalCdf(double x) { return 0.5 * std::erfc(-x / std::sqrt(2.0)); }

UncertainInput input(const std::string& name, const std::string& target, InputMode mode, Distribution d)
{
    UncertainInput in;
    in.name = name;
    in.target = target;
    in.mode = mode;
    in.distribution = d;
    return in;
}

double pearson(const std::vector<double>& x, const std::vector<double>& y)
{
    const double n = static_cast<double>(x.size());
    double mx = 0, my = 0;
    for (std::size_t i = 0; i < x.size(); ++i) {
        mx += x[i];
        my += y[i];
    }
    mx /= n;
    my /= n;
    double sxy = 0, sxx = 0, syy = 0;
    for (std::size_t i = 0; i < x.size(); ++i) {
        sxy += (x[i] - mx) * (y[i] - my);
        sxx += (x[i] - mx) * (x[i] - mx);
        syy += (y[i] - my) * (y[i] - my);
    }
    return sxy / std::sqrt(sxx * syy);
}

} // namespace

class TestDistributions : public QObject {
    Q_OBJECT

    static constexpr int kN = 200000;

    /// |sample - expected| within 5 standard errors.
    void checkMoments(const Distribution& d, double mean, double var, double fourthCentral)
    {
        const Moments m = sampleMoments(d, kN, 42);
        const double seMean = std::sqrt(var / kN);
        const double seVar = std::sqrt((fourthCentral - var * var) / kN);
        QVERIFY2(std::fabs(m.mean - mean) < 5 * seMean,
            qPrintable(QString("%1: mean %2, expected %3").arg(distributionKindName(d.kind)).arg(m.mean).arg(mean)));
        QVERIFY2(std::fabs(m.var - var) < 5 * seVar,
            qPrintable(QString("%1: variance %2, expected %3").arg(distributionKindName(d.kind)).arg(m.var).arg(var)));
    }

private slots:
    void normalMoments()
    {
        // N(2, 0.5^2): fourth central moment 3 sigma^4.
        checkMoments(Distribution::normal(2.0, 0.5), 2.0, 0.25, 3 * 0.0625);
        QCOMPARE(Distribution::normal(2.0, 0.5).fromStandardNormal(1.0), 2.5); // exact mean + sd z
    }

    void truncatedNormalMoments()
    {
        // N(0, 1) on [-1, 2]: mean (phi(a) - phi(b)) / Z, variance
        // 1 + (a phi(a) - b phi(b)) / Z - mean^2, Z = Phi(b) - Phi(a).
        const double a = -1.0, b = 2.0;
        const double z = stdNormalCdf(b) - stdNormalCdf(a);
        const double mean = (stdNormalPdf(a) - stdNormalPdf(b)) / z;
        const double var = 1.0 + (a * stdNormalPdf(a) - b * stdNormalPdf(b)) / z - mean * mean;
        const Distribution d = Distribution::truncatedNormal(0.0, 1.0, a, b);
        checkMoments(d, mean, var, 3 * var * var); // a bound on the 4th moment, generous for a truncated normal
        const Moments m = sampleMoments(d, kN, 43);
        QVERIFY(m.min >= a && m.max <= b);
        QVERIFY(m.min < a + 0.01 && m.max > b - 0.05); // the whole support is reached
        // Scaled and shifted: N(10, 2^2) on [8, 14] = 10 + 2 x (the one above).
        checkMoments(Distribution::truncatedNormal(10.0, 2.0, 8.0, 14.0), 10.0 + 2 * mean, 4 * var, 48 * var * var);
    }

    void uniformMoments()
    {
        // U(-1, 3): mean 1, variance (b - a)^2 / 12, 4th central moment (b - a)^4 / 80.
        checkMoments(Distribution::uniform(-1.0, 3.0), 1.0, 16.0 / 12.0, 256.0 / 80.0);
        const Moments m = sampleMoments(Distribution::uniform(-1.0, 3.0), kN, 44);
        QVERIFY(m.min >= -1.0 && m.max <= 3.0);
    }

    void logNormalMoments()
    {
        // ln x ~ N(0.1, 0.3^2): mean exp(mu + s^2/2), variance (e^{s^2} - 1) e^{2 mu + s^2}.
        const double mu = 0.1, s = 0.3;
        const double mean = std::exp(mu + s * s / 2);
        const double var = (std::exp(s * s) - 1) * std::exp(2 * mu + s * s);
        // 4th central moment: var^2 (e^{4s^2} + 2 e^{3s^2} + 3 e^{2s^2} - 3).
        const double w = std::exp(s * s);
        checkMoments(
            Distribution::logNormal(mu, s), mean, var, var * var * (w * w * w * w + 2 * w * w * w + 3 * w * w - 3));
        QVERIFY(sampleMoments(Distribution::logNormal(mu, s), 1000, 45).min > 0.0);
    }

    void triangularMoments()
    {
        // T(0, 1, 4): mean (a + b + c) / 3, variance (a^2 + b^2 + c^2 - ab - ac - bc) / 18.
        const double a = 0, c = 1, b = 4;
        const double mean = (a + b + c) / 3.0;
        const double var = (a * a + b * b + c * c - a * b - a * c - b * c) / 18.0;
        checkMoments(Distribution::triangular(a, c, b), mean, var, 2.4 * var * var); // kurtosis 2.4
        const Moments m = sampleMoments(Distribution::triangular(a, c, b), kN, 46);
        QVERIFY(m.min >= a && m.max <= b);
        // Median of this triangle: b - sqrt((b - a)(b - c) / 2).
        QVERIFY(std::fabs(Distribution::triangular(a, c, b).median() - (b - std::sqrt((b - a) * (b - c) / 2))) < 1e-12);
    }

    void badParameters()
    {
        QVERIFY(!Distribution::normal(0, -1).problem().empty());
        QVERIFY(!Distribution::uniform(2, 1).problem().empty());
        QVERIFY(!Distribution::triangular(0, 5, 4).problem().empty());
        QVERIFY(!Distribution::truncatedNormal(0, 1, 50, 60).problem().empty()); // no mass there
        QVERIFY(Distribution::truncatedNormal(0, 1, -2, 2).problem().empty());
    }

    void correlationRecovered()
    {
        UncertaintySpec u = UncertaintySpec::none();
        u.inputs.push_back(input("impulse", "motor.impulse", InputMode::Scale, Distribution::normal(1.0, 0.02)));
        u.inputs.push_back(input("burn", "motor.burn_time", InputMode::Scale, Distribution::normal(1.0, 0.05)));
        u.inputs.push_back(input("rail", "launcher.rail_length_m", InputMode::Offset, Distribution::normal(0.0, 0.1)));
        u.correlation.names = {"impulse", "burn", "rail"};
        u.correlation.matrix.resize(3, 3);
        u.correlation.matrix << 1.0, 0.7, -0.3, 0.7, 1.0, 0.0, -0.3, 0.0, 1.0;
        QVERIFY2(u.problem().empty(), u.problem().c_str());
        const SimulationCase sc;
        std::vector<double> a, b, c;
        for (long run = 1; run <= 20000; ++run) {
            const SampledInputs in = sampleRunInputs(u, sc, 5, run);
            a.push_back(in.values[0]);
            b.push_back(in.values[1]);
            c.push_back(in.values[2]);
        }
        // Standard error of r ~ (1 - r^2) / sqrt(N): 0.004 at 0.7, 0.006 at 0.3.
        QVERIFY(std::fabs(pearson(a, b) - 0.7) < 0.025);
        QVERIFY(std::fabs(pearson(a, c) + 0.3) < 0.03);
        QVERIFY(std::fabs(pearson(b, c)) < 0.03);
        // The marginals are untouched: sd 0.05 for the burn time.
        double m = 0, v = 0;
        for (double x : b)
            m += x;
        m /= b.size();
        for (double x : b)
            v += (x - m) * (x - m);
        QVERIFY(std::fabs(std::sqrt(v / (b.size() - 1)) - 0.05) < 0.002);
    }

    void notPositiveDefiniteNamesInputs()
    {
        UncertaintySpec u = UncertaintySpec::none();
        for (const char* n : {"a", "b", "c", "d"})
            u.inputs.push_back(input(n, "cd", InputMode::Scale, Distribution::normal(1.0, 0.1)));
        u.correlation.names = {"a", "b", "c"};
        u.correlation.matrix.resize(3, 3);
        // a~b and b~c strongly, a~c strongly negative: impossible.
        u.correlation.matrix << 1.0, 0.9, -0.9, 0.9, 1.0, 0.9, -0.9, 0.9, 1.0;
        const std::string p = u.problem();
        QVERIFY2(p.find("'a', 'b', 'c'") != std::string::npos && p.find("positive definite") != std::string::npos,
            p.c_str());
        EnsembleOptions o;
        o.runs = 2;
        o.flight = [](const SimulationCase&, const FlightOptions&) { return FlightResult{}; };
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, runMonteCarlo(SimulationCase{}, u, o));
        // Unknown name, asymmetric matrix, bad target: each named.
        u.correlation.matrix << 1.0, 0.5, 0.0, 0.4, 1.0, 0.0, 0.0, 0.0, 1.0;
        QVERIFY(u.problem().find("'b' and 'a'") != std::string::npos);
        u.correlation = {};
        u.inputs[3].target = "motor.colour";
        QVERIFY(u.problem().find("input 'd': unknown target 'motor.colour'") != std::string::npos);
    }

    void paperDrawsUnmovedAndStreamsPerInput()
    {
        // Adding extension inputs changes none of the paper's eleven draws
        // and one input's draws do not depend on the others.
        const UncertaintySpec base = UncertaintySpec::paperDefaults();
        UncertaintySpec more = base;
        more.inputs.push_back(
            input("delay", "recovery.deploy_delay_s", InputMode::Offset, Distribution::uniform(0, 2)));
        UncertaintySpec two = more;
        two.inputs.insert(two.inputs.begin(),
            input("cant", "component:Fins.cant_deg", InputMode::Offset, Distribution::triangular(-0.2, 0, 0.2)));
        const SimulationCase sc;
        for (long run = 1; run < 50; ++run) {
            const SampledInputs a = sampleRunInputs(base, sc, 11, run);
            const SampledInputs b = sampleRunInputs(more, sc, 11, run);
            const SampledInputs c = sampleRunInputs(two, sc, 11, run);
            QCOMPARE(a.cd, b.cd);
            QCOMPARE(a.thrust, b.thrust);
            QCOMPARE(a.declinationDeg, b.declinationDeg);
            QCOMPARE(a.azimuthDeg, b.azimuthDeg);
            QCOMPARE(a.dispersion.windOffsetEast, b.dispersion.windOffsetEast);
            QCOMPARE(a.dispersion.cdScale, b.dispersion.cdScale);
            QVERIFY(a.values.empty());
            QCOMPARE(b.values.size(), std::size_t(1));
            QVERIFY(b.values[0] >= 0.0 && b.values[0] <= 2.0);
            QCOMPARE(c.values[1], b.values[0]);              // same name, same stream, whatever comes before it
            QCOMPARE(a.windNormals.size(), std::size_t(30)); // the original's 15 weights per axis
        }
        QVERIFY(sampleRunInputs(more, sc, 11, 0).values.empty()); // the nominal draws nothing
    }

    void dispersionTargetsCompose()
    {
        UncertaintySpec u = UncertaintySpec::none();
        u.cd = NormalInput(0.1);
        u.inputs.push_back(input("cd_extra", "cd", InputMode::Scale, Distribution::uniform(1.2, 1.2)));
        u.inputs.push_back(input("decl", "launcher.declination_deg", InputMode::Offset, Distribution::uniform(2, 2)));
        const SampledInputs in = sampleRunInputs(u, SimulationCase{}, 3, 1);
        QCOMPARE(in.dispersion.cdScale, in.cd * 1.2);
        QCOMPARE(in.dispersion.declinationDeltaDeg, 2.0);
    }

    void xmlExtensionRoundTrip()
    {
        UncertaintySpec u = UncertaintySpec::paperDefaults();
        u.inputs.push_back(input("impulse", "motor.impulse", InputMode::Scale, Distribution::normal(1.0, 0.03)));
        u.inputs.push_back(
            input("burn", "motor.burn_time", InputMode::Scale, Distribution::truncatedNormal(1.0, 0.05, 0.9, 1.1)));
        u.inputs.push_back(
            input("alt", "recovery.deploy_altitude_m", InputMode::Offset, Distribution::uniform(-20, 20)));
        u.inputs.push_back(input("cda", "recovery.canopy_cd", InputMode::Scale, Distribution::logNormal(0.0, 0.1)));
        u.inputs.push_back(
            input("nose", "component:Nose cone.mass", InputMode::Scale, Distribution::triangular(0.9, 1.0, 1.2)));
        u.correlation.names = {"impulse", "burn"};
        u.correlation.matrix = Eigen::Matrix2d{{1.0, 0.4}, {0.4, 1.0}};
        const std::string xml = uncertaintyToXml(u);
        const UncertaintySpec v = parseUncertaintyXml(xml, "round.xml");
        QCOMPARE(v.inputs.size(), u.inputs.size());
        for (std::size_t i = 0; i < u.inputs.size(); ++i) {
            QCOMPARE(v.inputs[i].name, u.inputs[i].name);
            QCOMPARE(v.inputs[i].target, u.inputs[i].target);
            QVERIFY(v.inputs[i].mode == u.inputs[i].mode);
            QVERIFY(v.inputs[i].distribution.kind == u.inputs[i].distribution.kind);
            for (double p : {0.1, 0.5, 0.9})
                QCOMPARE(v.inputs[i].distribution.quantile(p), u.inputs[i].distribution.quantile(p));
        }
        QCOMPARE(v.correlation.names, u.correlation.names);
        QVERIFY(v.correlation.matrix == u.correlation.matrix);
        QCOMPARE(v.cd.sigma, u.cd.sigma); // the original's elements as before
        QVERIFY(v.wind.valid());
    }

    void xmlErrorsNameLineAndElement()
    {
        auto doc = [](const std::string& body) {
            return "<Uncertainty><Type>Default</Type>\n<StochasticCoefficients>\n<CD>0.2</CD>\n" + body +
                "</StochasticCoefficients></Uncertainty>";
        };
        auto message = [](const std::string& text) -> std::string {
            try {
                parseUncertaintyXml(text, "u.xml");
            } catch (const InputError& e) {
                return e.what();
            }
            return "";
        };
        std::string m = message(doc("<Inputs>\n<Input name=\"x\" target=\"motor.impulse\" distribution=\"gamma\" "
                                    "sd=\"1\"/>\n</Inputs>\n"));
        QVERIFY2(m.find("u.xml:5") != std::string::npos && m.find("gamma") != std::string::npos, m.c_str());
        m = message(doc("<Inputs>\n<Input name=\"x\" target=\"motor.impulse\" distribution=\"uniform\" low=\"1\"/>\n"
                        "</Inputs>\n"));
        QVERIFY2(m.find("u.xml:5") != std::string::npos && m.find("'high'") != std::string::npos, m.c_str());
        m = message(doc("<Inputs>\n<Input name=\"x\" target=\"motor.impulse\" sd=\"0.1\"/>\n<Input name=\"y\" "
                        "target=\"cd\" sd=\"0.1\"/>\n</Inputs>\n<Correlation inputs=\"x,y\">1,2;2,1;</Correlation>\n"));
        QVERIFY2(m.find("u.xml:8") != std::string::npos && m.find("outside [-1, 1]") != std::string::npos, m.c_str());
        m = message(doc("<Inputs>\n<Input name=\"x\" target=\"motor.impulse\" apply=\"offset\" sd=\"0.1\"/>\n"
                        "</Inputs>\n"));
        QVERIFY2(m.find("always a scale factor") != std::string::npos, m.c_str());
    }

    void caseTargetsChangeTheTables()
    {
        SimulationCase sc;
        sc.site.railLength = 2.0;
        Stage st;
        BodyTables& b = st.stack;
        // 10 N for 2 s then off: 20 N s.
        b.time = {0.0, 2.0, 2.1, 10.0};
        b.thrust = {10.0, 10.0, 0.0, 0.0};
        b.mass = {1.0, 0.8, 0.8, 0.8};
        Parachute apogee;
        apogee.cdA = 0.5;
        Parachute main;
        main.trigger = DeployTrigger::Altitude;
        main.altitude = 150.0;
        main.cdA = 2.0;
        b.parachutes = {apogee, main};
        sc.vehicle.stages.push_back(st);

        UncertaintySpec u = UncertaintySpec::none();
        u.inputs.push_back(input("i", "motor.impulse", InputMode::Scale, Distribution::uniform(1.1, 1.1)));
        u.inputs.push_back(input("t", "motor.burn_time", InputMode::Scale, Distribution::uniform(0.8, 0.8)));
        u.inputs.push_back(input("r", "launcher.rail_length_m", InputMode::Offset, Distribution::uniform(0.5, 0.5)));
        u.inputs.push_back(input("d", "recovery.deploy_delay_s", InputMode::Offset, Distribution::uniform(1.5, 1.5)));
        u.inputs.push_back(
            input("a", "recovery.deploy_altitude_m", InputMode::Offset, Distribution::uniform(-50, -50)));
        u.inputs.push_back(input("c", "recovery.canopy_cd", InputMode::Scale, Distribution::uniform(0.9, 0.9)));
        QVERIFY(hasCaseInputs(u));
        const SampledInputs in = sampleRunInputs(u, sc, 1, 1);
        SimulationCase rc = sc;
        applyCaseInputs(u, in, rc);
        const BodyTables& p = rc.vehicle.stages[0].stack;
        auto impulse = [](const BodyTables& t) {
            double s = 0;
            for (std::size_t i = 1; i < t.time.size(); ++i)
                s += 0.5 * (t.thrust[i] + t.thrust[i - 1]) * (t.time[i] - t.time[i - 1]);
            return s;
        };
        // Burn to 2.1 s (the tail-off included) scaled by 0.8, coast shifted.
        QCOMPARE(p.time[1], 1.6);
        QVERIFY(std::fabs(p.time[2] - 1.68) < 1e-12);
        QVERIFY(std::fabs(p.time[3] - (10.0 - 0.2 * 2.1)) < 1e-12);
        QVERIFY(std::fabs(impulse(p) / impulse(b) - 1.1) < 1e-12);
        QCOMPARE(p.mass, b.mass);
        QCOMPARE(rc.site.railLength, 2.5);
        QVERIFY(p.parachutes[0].trigger == DeployTrigger::ApogeeDelay);
        QCOMPARE(p.parachutes[0].delay, 1.5);
        QCOMPARE(p.parachutes[0].cdA, 0.45);
        QCOMPARE(p.parachutes[1].altitude, 100.0);
        QCOMPARE(p.parachutes[1].cdA, 1.8);
        // The nominal run is untouched.
        SimulationCase nominal = sc;
        applyCaseInputs(u, sampleRunInputs(u, sc, 1, 0), nominal);
        QCOMPARE(nominal.vehicle.stages[0].stack.time, b.time);
    }

    void thrustMisalignmentTiltsTheFlight()
    {
        // The sample rocket on a vertical rail in still air lands near the
        // pad; a 1 deg misaligned thrust line pushes it off to one side, and
        // turning the tilt by 180 deg about the roll axis mirrors the drift.
        SimulationCase sc = readSimulationInput(std::string(ROCKETSIM_TEST_DATA_DIR) + "/crs/SimulationInput.xml").sc;
        sc.wind = WindProfile{};
        sc.site.declinationDeg = 0.0;
        sc.settings.recordSteps = false;
        const FlightResult straight = simulateFlight(sc);
        FlightOptions a, b;
        a.dispersion.thrustMisalignmentDeg = b.dispersion.thrustMisalignmentDeg = 1.0;
        b.dispersion.thrustMisalignmentRollDeg = 180.0;
        const FlightResult fa = simulateFlight(sc, a), fb = simulateFlight(sc, b);
        QCOMPARE(fa.status, FlightStatus::Ok);
        QCOMPARE(fb.status, FlightStatus::Ok);
        const Eigen::Vector2d p0(straight.summary.landingEast, straight.summary.landingNorth);
        const Eigen::Vector2d pa(fa.summary.landingEast, fa.summary.landingNorth);
        const Eigen::Vector2d pb(fb.summary.landingEast, fb.summary.landingNorth);
        QVERIFY2(p0.norm() < 1.0, qPrintable(QString::number(p0.norm())));
        QVERIFY2(pa.norm() > 10.0, qPrintable(QString::number(pa.norm())));
        QVERIFY2((pa + pb).norm() < 0.05 * pa.norm(), qPrintable(QString("%1 %2").arg(pa.norm()).arg(pb.norm())));
        QVERIFY(fa.summary.apogee < straight.summary.apogee); // a tilted climb peaks lower
        // Through the ensemble: a drawn misalignment acts the same way.
        UncertaintySpec u = UncertaintySpec::none();
        u.inputs.push_back(input("mis", "motor.misalignment_deg", InputMode::Offset, Distribution::uniform(1.0, 1.0)));
        const SampledInputs in = sampleRunInputs(u, sc, 1, 1);
        QCOMPARE(in.dispersion.thrustMisalignmentDeg, 1.0);
    }
};

QTEST_GUILESS_MAIN(TestDistributions)
#include "test_distributions.moc"
