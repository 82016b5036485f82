#pragma once
// Start-up of the desktop program, shared by main() and the tests:
// application names, the OpenGL surface format VTK needs, command-line
// handling (open a file, --screenshot mode, the headless --save-as and
// --export-summary commands).
class QApplication;

namespace app {

/// Before QApplication exists: organisation / application names, high-DPI
/// policy and the default OpenGL surface format.
void prepareApplication();
/// Before QApplication exists: when the command line asks for something
/// that shows no window (--help, --version, --save-as, --export-summary)
/// and no platform was chosen, use Qt's offscreen platform so that it works
/// without a display. Returns true if it chose offscreen.
bool chooseHeadlessPlatform(int argc, char** argv);
/// Parse the command line, show the main window (or take a screenshot) and
/// run the event loop; returns the exit status.
int runApplication(QApplication& a);

} // namespace app
