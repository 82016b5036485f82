#pragma once
// Opening and saving whole projects, through the designer library: any
// input by designer::openInput (the design file .rsim, OpenRocket .ork, the
// original system's SimulationInput.xml: the same way in as rocketsim-cli),
// saving by designer::projectToXml written atomically, and the export to
// the original's SimulationInput.xml. Errors: std::runtime_error (or the
// designer's InputError) naming the file, line and field.
#include <QString>
#include <QStringList>

#include "designer/formats/open_input.h"

namespace app {

class Document;

struct OpenedProject {
    designer::OpenedInput input; ///< the project, the file, its kind and warnings
    QStringList warnings;
    bool keepPath = true; ///< false for imports (Save asks for a new name)
};

/// Any supported file (designer::openInput, its default case).
OpenedProject openProject(const QString& path);

/// Save the document's project as a design file; atomic (QSaveFile).
/// Throws std::runtime_error, also for a project of imported tables.
void saveProject(const Document& doc, const QString& path);

/// Export the nominal project as the original's SimulationInput.xml;
/// returns the format's warnings (what it cannot hold).
QStringList exportSimulationInput(const Document& doc, const QString& path, bool monteCarlo);

} // namespace app
