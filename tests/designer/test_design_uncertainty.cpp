// The design file's <Uncertainty> with inputs beyond the paper's eleven
// (issue 17): extension inputs and their correlation survive a save and a
// load byte for byte, reach the ensemble's spec, and a bad one is reported
// with the file, line and element.
#include <QtTest>

#include <string>

#include "designer/formats/design_file.h"
#include "simcore/core/input_error.h"

using namespace designer;

namespace {
std::string example(const char* name) { return std::string(ROCKETSIM_RESOURCES_DIR) + "/examples/" + name; }

simcore::UncertainInput input(
    const std::string& name, const std::string& target, simcore::InputMode mode, const simcore::Distribution& d)
{
    simcore::UncertainInput in;
    in.name = name;
    in.target = target;
    in.mode = mode;
    in.distribution = d;
    return in;
}
} // namespace

class TestDesignUncertainty : public QObject {
    Q_OBJECT

private slots:
    void extensionInputsRoundTrip()
    {
        Design d = loadDesign(example("example.rsim"));
        d.hasUncertainty = true;
        d.uncertainty.inputs = {
            input("impulse", "motor.impulse", simcore::InputMode::Scale, simcore::Distribution::normal(1.0, 0.03)),
            input("burn", "motor.burn_time", simcore::InputMode::Scale,
                simcore::Distribution::truncatedNormal(1.0, 0.05, 0.85, 1.15)),
            input("rail", "launcher.rail_length_m", simcore::InputMode::Offset,
                simcore::Distribution::uniform(-0.1, 0.1)),
            input("cant", "component:Fins.cant_deg", simcore::InputMode::Offset,
                simcore::Distribution::triangular(-0.3, 0.0, 0.2)),
            input(
                "chute", "recovery.canopy_cd", simcore::InputMode::Scale, simcore::Distribution::logNormal(0.0, 0.08))};
        d.uncertainty.correlation.names = {"impulse", "burn"};
        d.uncertainty.correlation.matrix = Eigen::Matrix2d{{1.0, -0.35}, {-0.35, 1.0}};
        const std::string text = designToXml(d);
        QVERIFY(text.find("target=\"component:Fins.cant_deg\"") != std::string::npos);
        const Design b = parseDesign(text, "mem.rsim");
        QCOMPARE(designToXml(b), text); // byte for byte
        const simcore::UncertaintySpec& u = b.uncertainty;
        QCOMPARE(u.inputs.size(), std::size_t(5));
        QCOMPARE(u.inputs[3].name, std::string("cant"));
        QVERIFY(u.inputs[3].distribution.kind == simcore::DistributionKind::Triangular);
        QCOMPARE(u.inputs[3].distribution.low, -0.3);
        QCOMPARE(u.inputs[3].distribution.high, 0.2);
        QCOMPARE(u.inputs[1].distribution.high, 1.15);
        QCOMPARE(u.correlation.matrix(0, 1), -0.35);
        // The ensemble's spec carries them (scenario overrides aside).
        QCOMPARE(b.uncertaintyFor(-1).inputs.size(), std::size_t(5));
    }

    void badExtensionNamesLine()
    {
        Design d = loadDesign(example("example.rsim"));
        d.hasUncertainty = true;
        d.uncertainty.inputs = {
            input("x", "motor.impulse", simcore::InputMode::Scale, simcore::Distribution::normal(1.0, 0.03))};
        std::string text = designToXml(d);
        const std::string good = "target=\"motor.impulse\"";
        const std::size_t at = text.find(good);
        QVERIFY(at != std::string::npos);
        text.replace(at, good.size(), "target=\"motor.sparkle\"");
        const int line = static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(at), '\n')) + 1;
        try {
            parseDesign(text, "bad.rsim");
            QFAIL("no error");
        } catch (const simcore::InputError& e) {
            QCOMPARE(e.file(), std::string("bad.rsim"));
            QVERIFY2(e.line() == line - 1 || e.line() == line, e.what()); // the <Inputs> line
            QVERIFY2(std::string(e.what()).find("unknown target 'motor.sparkle'") != std::string::npos, e.what());
        }
    }
};

QTEST_GUILESS_MAIN(TestDesignUncertainty)
#include "test_design_uncertainty.moc"
