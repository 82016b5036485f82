// The interactive widget against the offscreen export: the same scene and
// camera must give the same picture (QOpenGLWidget::grabFramebuffer versus
// viz::OffscreenView), and picking and camera presets must work through the
// widget. Needs an X server (xvfb-run -a).
#include <QtTest>

#include <QApplication>

#include <cstdlib>

#include "simcore/formats/csv.h"
#include "simcore/statistics/statistics.h"
#include "viz/offscreen.h"
#include "viz/scene.h"
#include "viz/statistics_adapter.h"
#include "viz/view_widget.h"

using namespace viz;

namespace {

const simcore::TrackSet& referenceSet()
{
    static const simcore::TrackSet s =
        simcore::readTrajectoryCsv(std::string(ROCKETSIM_TEST_DATA_DIR) + "/crs/rocket_trajectories.csv");
    return s;
}

void fillScene(EnsembleScene& s)
{
    s.setTracks(referenceSet(), 50);
    const auto st = simcore::trajectoryStatistics(referenceSet());
    s.setMeanTrajectory(st.mean);
    s.setSigmaVolume(tubeData(st, 1.0));
}

} // namespace

class TestViewWidget : public QObject {
    Q_OBJECT
private slots:
    void widgetFrameMatchesOffscreenRender()
    {
        EnsembleScene scene;
        fillScene(scene);
        scene.setView(ViewPreset::Isometric);
        ViewWidget w;
        w.setScene(&scene);
        w.resize(640, 480);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        const QImage grabbed = w.grabFramebuffer().convertToFormat(QImage::Format_RGB888);
        QCOMPARE(grabbed.size(), QSize(640, 480));
        // The offscreen view with no preset uses the scene's shared camera,
        // which the widget has just fitted: the same view.
        OffscreenView off(scene, 640, 480);
        const QImage exported = off.render();
        const ImageDifference d = compareImages(grabbed, exported);
        if (d.rms >= 6.0) {
            const QString dir = QString(ROCKETSIM_BINARY_DIR) + "/baselines-new";
            QDir().mkpath(dir);
            grabbed.save(dir + "/widget_grab.png");
            exported.save(dir + "/widget_offscreen.png");
        }
        // Same scene, camera and GL implementation. Measured here: about 200
        // pixels (0.07 %) differ, all along the 3-pixel-wide nominal and mean
        // lines: Mesa draws wide lines differently in the widget's core
        // profile context than in the offscreen window. Every other pixel is
        // identical. A wrong camera, a lost volume or a blank frame gives an
        // RMS above 10 (see test_render), so the bounds below still bite.
        QVERIFY2(d.rms < 6.0 && d.fractionOver < 0.002,
            qPrintable(QString("RMS %1, %2 % of pixels off").arg(d.rms).arg(100 * d.fractionOver)));
        // And the frame is not empty (a black or blank grab cannot pass).
        long dark = 0, white = 0;
        for (int y = 0; y < grabbed.height(); ++y)
            for (int x = 0; x < grabbed.width(); ++x) {
                const QColor c = grabbed.pixelColor(x, y);
                if (c.lightness() < 30)
                    ++dark;
                if (c == QColor(255, 255, 255))
                    ++white;
            }
        QVERIFY(white > 640 * 480 / 2);
        QVERIFY(white < 640 * 480 * 98 / 100);
        QVERIFY(dark < 640 * 480 / 10);
    }
    void cameraMovesChangeTheFrame()
    {
        EnsembleScene scene;
        fillScene(scene);
        ViewWidget w;
        w.setScene(&scene);
        w.resize(400, 300);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        const QImage a = w.grabFramebuffer();
        w.setView(ViewPreset::Top);
        const QImage b = w.grabFramebuffer();
        QVERIFY(compareImages(a, b).rms > 10.0);
        // Orbit by dragging: the picture changes; reset brings the preset back.
        QTest::mousePress(&w, Qt::LeftButton, {}, QPoint(200, 150));
        QMouseEvent move(
            QEvent::MouseMove, QPointF(260, 170), w.mapToGlobal(QPointF(260, 170)), Qt::LeftButton, Qt::LeftButton, {});
        QApplication::sendEvent(&w, &move);
        QTest::mouseRelease(&w, Qt::LeftButton, {}, QPoint(260, 170));
        const QImage c = w.grabFramebuffer();
        QVERIFY(compareImages(b, c).rms > 5.0);
        w.resetCamera();
        QCOMPARE(compareImages(b, w.grabFramebuffer()).rms, 0.0);
    }
    void lifecycleWithoutShowing()
    {
        // Created and destroyed without ever being shown (no GL context),
        // and a scene swapped while shown: no crash, the new scene is drawn.
        {
            ViewWidget w;
        }
        EnsembleScene a, b;
        fillScene(a);
        b.setTracks(referenceSet(), 5);
        ViewWidget w;
        w.setScene(&a);
        w.resize(300, 200);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        const QImage ia = w.grabFramebuffer();
        w.setScene(&b);
        const QImage ib = w.grabFramebuffer();
        QVERIFY(compareImages(ia, ib).rms > 5.0);
        w.setScene(nullptr);
        (void)w.grabFramebuffer();
        QCOMPARE(w.pickRun(QPoint(10, 10)), -1);
    }
    void clickPicksATrajectory()
    {
        EnsembleScene scene;
        scene.setTracks(referenceSet(), 6);
        scene.setColorMode(ColorMode::Run);
        scene.setEmphasiseNominal(false);
        scene.setShowLegend(false);
        scene.setShowAxes(false);
        scene.setShowGroundGrid(false);
        scene.setShowLandingPoints(false);
        scene.setShowScaleBar(false);
        scene.setView(ViewPreset::Top);
        ViewWidget w;
        w.setScene(&scene);
        w.resize(500, 400);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        const QImage img = w.grabFramebuffer().convertToFormat(QImage::Format_RGB888);
        QSignalSpy spy(&w, &ViewWidget::trajectoryPicked);
        int expected = -1;
        QPoint at;
        for (int run : scene.shownRuns()) {
            if (run == 0)
                continue;
            const QColor c = QColor::fromHsv(static_cast<int>(std::fmod(run * 137.508, 360.0)), 170, 200);
            for (int y = 0; y < img.height() && expected < 0; ++y)
                for (int x = 0; x < img.width(); ++x) {
                    const QColor p = img.pixelColor(x, y);
                    if (std::abs(p.red() - c.red()) <= 2 && std::abs(p.green() - c.green()) <= 2 &&
                        std::abs(p.blue() - c.blue()) <= 2) {
                        expected = run;
                        at = QPoint(x, y);
                        break;
                    }
                }
            if (expected >= 0)
                break;
        }
        QVERIFY(expected > 0);
        QCOMPARE(w.pickRun(at), expected);
        QTest::mouseClick(&w, Qt::LeftButton, {}, at);
        QCOMPARE(spy.count(), 1);
        QCOMPARE(spy.at(0).at(0).toInt(), expected);
    }
};

int main(int argc, char** argv)
{
    if (!std::getenv("DISPLAY")) {
        std::fputs("test_view_widget needs an X server for OpenGL: run it under xvfb-run -a\n", stderr);
        return 1;
    }
    // No setDefaultSurfaceFormat() here: the widget must ask for the
    // context VTK needs by itself (as the desktop program relies on).
    QApplication app(argc, argv);
    TestViewWidget t;
    return QTest::qExec(&t, argc, argv);
}

#include "test_view_widget.moc"
