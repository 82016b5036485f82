// The 3-D rocket model from the designer's geometry: dimensions against the
// design (hand values) and an image baseline. Needs an X server (xvfb-run -a)
// for the rendering part.
#include <QtTest>

#include <QApplication>
#include <QDir>

#include <cstdlib>

#include "designer/model/components.h"
#include "viz/offscreen.h"
#include "viz/scene.h"

using namespace designer;

namespace {

// Ogive nose 150 x 12.5 mm, tube 450 mm, three trapezoidal fins (root 70,
// tip 35, span 50, sweep 35 mm, 3 mm thick) at the tube's aft end.
Rocket simpleRocket()
{
    Rocket r = makeEmptyRocket();
    Component nose = makeComponent(ComponentKind::NoseCone);
    auto& n = std::get<NoseCone>(nose.data);
    n.shape = NoseShape::Ogive;
    n.shapeParameter = 1.0;
    n.length = 0.15;
    n.baseRadius = 0.0125;
    Component tube = makeComponent(ComponentKind::BodyTube);
    auto& b = std::get<BodyTube>(tube.data);
    b.length = 0.45;
    b.outerRadius = 0.0125;
    Component fins = makeComponent(ComponentKind::TrapezoidalFinSet);
    auto& f = std::get<TrapezoidalFinSet>(fins.data);
    f.fins.count = 3;
    f.fins.thickness = 0.003;
    f.rootChord = 0.07;
    f.tipChord = 0.035;
    f.span = 0.05;
    f.sweepLength = 0.035;
    fins.placement = {AxialMethod::Bottom, 0.0};
    tube.children.push_back(fins);
    r.stages[0].components = {nose, tube};
    normaliseIds(r);
    return r;
}

} // namespace

class TestRocketModel : public QObject {
    Q_OBJECT
private slots:
    void modelHasTheDesignDimensions()
    {
        viz::EnsembleScene s;
        const long tris = s.setRocket(simpleRocket());
        QVERIFY(tris > 500);
        const auto b = s.bounds();
        // Tail at 0, nose tip at 0.60 m.
        QVERIFY(std::abs(b[4]) < 1e-6);
        QVERIFY(std::abs(b[5] - 0.60) < 1e-6);
        // First fin at angle 0 along +x: body radius + span = 62.5 mm.
        QVERIFY2(std::abs(b[1] - 0.0625) < 1e-3, qPrintable(QString::number(b[1])));
        // Other fins at 120 and 240 degrees: x = -62.5 mm * cos 60 = -31.25 mm,
        // y = +-62.5 mm * sin 60 = +-54.1 mm (plus half the thickness).
        QVERIFY2(std::abs(b[0] + 0.03125) < 2e-3, qPrintable(QString::number(b[0])));
        QVERIFY2(std::abs(b[3] - 0.0541) < 2e-3, qPrintable(QString::number(b[3])));
        s.clearRocket();
        QVERIFY(s.bounds()[5] < 0.5); // the model is gone
    }
    void modelImage()
    {
        viz::EnsembleScene s;
        s.setRocket(simpleRocket());
        s.setShowGroundGrid(false);
        s.setShowScaleBar(false);
        s.setAxisScaling(viz::AxisScaling::TrueShape);
        const QImage img = viz::renderToImage(s, 640, 480, viz::ViewPreset::Isometric);
        // The red nose cone is drawn.
        long red = 0;
        for (int y = 0; y < img.height(); ++y)
            for (int x = 0; x < img.width(); ++x) {
                const QColor c = img.pixelColor(x, y);
                if (c.red() > c.green() + 80 && c.red() > c.blue() + 80)
                    ++red;
            }
        QVERIFY(red > 100);
        const QString base = QString(ROCKETSIM_TEST_DATA_DIR) + "/baselines/rocket_model.png";
        const QString outDir = QString(ROCKETSIM_BINARY_DIR) + "/baselines-new";
        const QImage ref(base);
        const viz::ImageDifference d = viz::compareImages(img, ref);
        if (ref.isNull() || d.rms > 3.0 || d.fractionOver > 0.005) {
            QDir().mkpath(outDir);
            img.save(outDir + "/rocket_model.png");
            QFAIL(qPrintable(
                QString("rocket_model differs from %1 (RMS %2); new image in %3").arg(base).arg(d.rms).arg(outDir)));
        }
    }
};

int main(int argc, char** argv)
{
    if (!std::getenv("DISPLAY")) {
        std::fputs("test_rocket_model needs an X server for OpenGL: run it under xvfb-run -a\n", stderr);
        return 1;
    }
    QApplication app(argc, argv);
    TestRocketModel t;
    return QTest::qExec(&t, argc, argv);
}

#include "test_rocket_model.moc"
