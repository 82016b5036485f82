// rocketsim: the desktop program. `rocketsim FILE` opens a design;
// `rocketsim --screenshot OUT.png [--tab NAME] [--size WxH] [--run nominal|ensemble|scenarios] FILE`
// renders the window offscreen to a PNG and exits (docs and CI).
#include <QApplication>
#include <QCommandLineParser>
#include <QSettings>
#include <QSurfaceFormat>
#include <QTimer>
#include <cstdio>

#include "guiapp.h"

int main(int argc, char** argv)
{
    app::prepareApplication();
    QApplication a(argc, argv);
    return app::runApplication(a);
}
