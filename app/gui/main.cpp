// rocketsim: the desktop program. `rocketsim FILE` opens a design;
// `rocketsim --screenshot OUT.png [--tab NAME] [--size WxH] [--run nominal|ensemble|scenarios] FILE`
// renders the window offscreen to a PNG and exits (docs and CI);
// `rocketsim --save-as OUT.rsim FILE` and
// `rocketsim --run nominal|ensemble [--runs N] [--seed S] --export-summary OUT.json FILE`
// work headless (no display needed), as do --help and --version.
#include <QApplication>

#include "guiapp.h"

int main(int argc, char** argv)
{
    app::prepareApplication();
    // Before QApplication: a command that shows no window must not need a
    // display (without one, Qt's xcb platform aborts in the constructor).
    app::chooseHeadlessPlatform(argc, argv);
    QApplication a(argc, argv);
    return app::runApplication(a);
}
