#pragma once
// Loading and saving whole projects: the design file (.rsim, through the
// designer library, with the launch conditions, uncertainty and scenarios),
// OpenRocket import (.ork) and the original system's SimulationInput.xml
// (import and export). Errors: std::runtime_error naming the file, line and
// field.
#include <QString>
#include <QStringList>
#include <QVector>

#include "model.h"
#include "rocketmodel.h"

namespace app {

class Document;

struct ProjectData {
    RocketDesign rocket;
    SiteSettings site;
    simcore::AtmosphereSpec atmosphere;
    simcore::WindProfile wind = defaultWind();
    UncertaintySettings uncertainty;
    QVector<Scenario> scenarios;
    QStringList warnings;
    bool keepPath = true; ///< false for imports (Save asks for a new name)
};

/// Any supported file, chosen by extension (.rsim, .ork, .rkt, .CDX1, .xml).
ProjectData loadProject(const QString& path);
ProjectData loadCrsInput(const QString& path);
ProjectData loadOrk(const QString& path);
/// RockSim (.rkt) or RASAero II (.CDX1) through designer::openInput.
ProjectData loadForeign(const QString& path);
/// Write the design as a RASAero II file (designer::saveRasAero); what the
/// format cannot hold goes to `warnings`. Throws std::runtime_error.
void exportRasAero(const Document& doc, const QString& path, QStringList* warnings);
ProjectData loadDesign(const QString& path);

/// Save the document as a design file; atomic. Throws std::runtime_error.
void saveDesign(const Document& doc, const QString& path);

/// Export the base case as the original's SimulationInput.xml; returns the
/// format's warnings (what it cannot hold).
QStringList exportSimulationInput(const Document& doc, const QString& path, bool monteCarlo);

} // namespace app
