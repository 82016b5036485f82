#include "guiapp.h"

#include <QApplication>
#include <QCheckBox>
#include <QCommandLineParser>
#include <QDir>
#include <QFileInfo>
#include <QGuiApplication>
#include <QSettings>
#include <QSurfaceFormat>
#include <QTabWidget>
#include <QTimer>
#include <cstdio>

#include "document.h"
#include "exporters.h"
#include "mainwindow.h"
#include "resultstab.h"
#include "runner.h"
#include "scenariostab.h"
#include "simcore/core/version.h"
#include "view3dtab.h"

namespace app {

void prepareApplication()
{
    QCoreApplication::setOrganizationName(QStringLiteral("RocketrySimulator"));
    QCoreApplication::setApplicationName(QStringLiteral("rocketsim"));
    QCoreApplication::setApplicationVersion(QString::fromLatin1(simcore::version()));
    // Ties the windows to the installed desktop entry (Wayland, task bars).
    QGuiApplication::setDesktopFileName(QStringLiteral("io.github.rocketsim.RocketrySimulator"));
    QGuiApplication::setHighDpiScaleFactorRoundingPolicy(Qt::HighDpiScaleFactorRoundingPolicy::PassThrough);
    QSurfaceFormat f;
    f.setVersion(3, 2);
    f.setProfile(QSurfaceFormat::CoreProfile);
    f.setDepthBufferSize(24);
    f.setStencilBufferSize(8);
    f.setSamples(0);
    QSurfaceFormat::setDefaultFormat(f);
}

int runApplication(QApplication& a)
{
    QCommandLineParser p;
    p.setApplicationDescription(QCoreApplication::translate("main", "Rocketry Simulator desktop program"));
    p.addHelpOption();
    p.addVersionOption();
    QCommandLineOption shot(
        "screenshot", QCoreApplication::translate("main", "Render the window to OUT.png and exit."), "OUT.png");
    QCommandLineOption tab("tab",
        QCoreApplication::translate("main", "Tab to show: design, launch, uncertainty, scenarios, results, 3d."),
        "NAME");
    QCommandLineOption size(
        "size", QCoreApplication::translate("main", "Window size for the screenshot."), "WxH", "1280x820");
    QCommandLineOption run(
        "run", QCoreApplication::translate("main", "Before the screenshot: nominal, ensemble or scenarios."), "WHAT");
    QCommandLineOption runs(
        "runs", QCoreApplication::translate("main", "Runs of the ensemble (overrides the design's)."), "N");
    QCommandLineOption chart("chart",
        QCoreApplication::translate(
            "main", "Results chart to show: altitude, speed, acceleration, aoa, stability, landing."),
        "NAME");
    QCommandLineOption compare("compare",
        QCoreApplication::translate("main", "3-D tab: show the comparison of the shown scenario with the base case."));
    QCommandLineOption lang(
        "language", QCoreApplication::translate("main", "User interface language: en, de, fr."), "CODE");
    p.addOptions({shot, tab, size, run, runs, chart, compare, lang});
    p.addPositionalArgument("file",
        QCoreApplication::translate("main", "Design (.rsim), OpenRocket (.ork) or SimulationInput.xml to open."));
    p.process(a);

    const QString code = p.isSet(lang) ? p.value(lang) : QSettings().value("language", "en").toString();
    installLanguage(code);
    MainWindow w;
    if (p.isSet(lang))
        w.setLanguage(code, !p.isSet(shot)); // a screenshot's language is not remembered
    const bool screenshot = p.isSet(shot);
    if (screenshot)
        w.setProperty("noDialogs", true);
    if (!p.positionalArguments().isEmpty()) {
        QString error;
        if (!w.openFile(p.positionalArguments().front(), &error)) {
            std::fprintf(stderr, "rocketsim: %s\n", qPrintable(error));
            if (screenshot)
                return 2;
        }
    }
    if (!screenshot) {
        w.show();
        QTimer::singleShot(0, &w, [&w] { w.offerRecovery(); });
        return a.exec();
    }

    // Screenshot mode.
    const QStringList wh = p.value(size).split(QLatin1Char('x'));
    const int width = wh.value(0).toInt(), height = wh.value(1).toInt();
    if (wh.size() != 2 || width < 200 || height < 150) {
        std::fprintf(stderr, "rocketsim: --size wants WxH, e.g. 1280x820\n");
        return 2;
    }
    if (p.isSet(runs)) {
        UncertaintySettings u = w.document()->uncertainty();
        u.runs = std::max(1, p.value(runs).toInt());
        w.document()->applyUncertainty(u); // a command-line setting, not an edit
    }
    w.resize(width, height);
    w.show();
    QCoreApplication::processEvents();
    if (p.isSet(run)) {
        const QString what = p.value(run);
        if (what == QLatin1String("nominal"))
            w.runNominal();
        else if (what == QLatin1String("ensemble"))
            w.runEnsemble();
        else if (what == QLatin1String("scenarios")) {
            if (w.document()->scenarios().isEmpty())
                w.scenariosTab()->addPaperScenarios();
            w.runEnsemble();
            w.runAllScenarios();
        } else {
            std::fprintf(stderr, "rocketsim: --run wants nominal, ensemble or scenarios\n");
            return 2;
        }
        if (!w.runner()->waitForIdle(30 * 60 * 1000)) {
            std::fprintf(stderr, "rocketsim: the run did not finish\n");
            return 1;
        }
        if (what == QLatin1String("scenarios"))
            w.scenariosTab()->compare(true);
        const QString err = w.property("lastError").toString();
        if (!err.isEmpty())
            std::fprintf(stderr, "rocketsim: %s\n", qPrintable(err));
    }
    if (p.isSet(tab) && !w.selectTab(p.value(tab))) {
        std::fprintf(stderr, "rocketsim: unknown tab '%s'\n", qPrintable(p.value(tab)));
        return 2;
    }
    if (p.isSet(chart)) {
        const int i =
            QStringList{"altitude", "speed", "acceleration", "aoa", "stability", "landing"}.indexOf(p.value(chart));
        if (i < 0) {
            std::fprintf(stderr, "rocketsim: unknown chart '%s'\n", qPrintable(p.value(chart)));
            return 2;
        }
        w.resultsTab()->chartTabs()->setCurrentIndex(i);
    }
    if (p.isSet(compare))
        if (auto* box = w.findChild<QCheckBox*>("view3dCompare"))
            box->setChecked(true);
    for (int i = 0; i < 10; ++i) {
        QCoreApplication::processEvents();
    }
    if (auto* v = qobject_cast<View3DTab*>(w.tabs()->currentWidget()))
        v->render();
    QCoreApplication::processEvents();
    try {
        writeWidgetPng(&w, p.value(shot));
    } catch (const std::exception& e) {
        std::fprintf(stderr, "rocketsim: %s\n", e.what());
        return 1;
    }
    std::fprintf(stdout, "%s\n", qPrintable(p.value(shot)));
    return 0;
}

} // namespace app
