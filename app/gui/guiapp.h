#pragma once
// Start-up of the desktop program, shared by main() and the tests:
// application names, the OpenGL surface format VTK needs, command-line
// handling (open a file, --screenshot mode).
class QApplication;

namespace app {

/// Before QApplication exists: organisation / application names, high-DPI
/// policy and the default OpenGL surface format.
void prepareApplication();
/// Parse the command line, show the main window (or take a screenshot) and
/// run the event loop; returns the exit status.
int runApplication(QApplication& a);

} // namespace app
