#include "projectio.h"

#include <QFileInfo>
#include <stdexcept>

#include "designer/ork_import.h"
#include "document.h"
#include "simcore/crs_io.h"

namespace app {

ProjectData loadCrsInput(const QString& path)
{
    const simcore::SimulationInput in = simcore::readSimulationInput(path.toStdString());
    ProjectData p;
    p.rocket.useImportedTables = true;
    p.rocket.importedVehicle = in.sc.vehicle;
    p.rocket.importedFrom = QFileInfo(path).fileName();
    p.rocket.rocket.name = QFileInfo(path).completeBaseName().toStdString();
    p.site.site = in.sc.site;
    p.site.maxTime = in.sc.settings.maxTime;
    p.atmosphere = in.sc.atmosphere;
    p.wind = in.sc.wind;
    if (p.wind.name.empty())
        p.wind.name = QFileInfo(path).completeBaseName().toStdString();
    if (in.iterations > 1)
        p.uncertainty.runs = int(std::min<long>(in.iterations, 1000000));
    p.keepPath = false;
    return p;
}

ProjectData loadOrk(const QString& path)
{
    const designer::OrkImport imp = designer::importOrk(path.toStdString());
    ProjectData p;
    p.rocket.rocket = imp.design;
    if (!imp.simulations.empty()) {
        const auto& s = imp.simulations.front();
        p.site.site.railLength = s.site.railLength > 0 ? s.site.railLength : p.site.site.railLength;
        p.site.site.declinationDeg = s.site.declinationDeg;
        p.site.site.azimuthDeg = s.site.azimuthDeg;
        p.site.site.altitude = s.site.altitude;
        if (s.latitudeDeg != 0.0 || s.longitudeDeg != 0.0) {
            p.site.latitudeDeg = s.latitudeDeg;
            p.site.longitudeDeg = s.longitudeDeg;
        }
        if (!s.wind.empty())
            p.wind = s.wind;
        if (s.maxTime > 0)
            p.site.maxTime = s.maxTime;
    }
    for (const auto& w : imp.warnings)
        p.warnings << QString::fromStdString(w);
    p.keepPath = false;
    return p;
}

ProjectData loadDesign(const QString& path)
{
    throw std::runtime_error(path.toStdString() + ": reading design files (.rsim) is not available in this build yet");
}

ProjectData loadProject(const QString& path)
{
    const QString ext = QFileInfo(path).suffix().toLower();
    if (!QFileInfo::exists(path))
        throw std::runtime_error(path.toStdString() + ": no such file");
    if (ext == QLatin1String("ork"))
        return loadOrk(path);
    if (ext == QLatin1String("xml"))
        return loadCrsInput(path);
    return loadDesign(path);
}

void saveDesign(const Document&, const QString& path)
{
    throw std::runtime_error(path.toStdString() + ": writing design files (.rsim) is not available in this build yet");
}

QStringList exportSimulationInput(const Document& doc, const QString& path, bool monteCarlo)
{
    simcore::SimulationInput in;
    in.sc = doc.simulationCase();
    const bool two = in.sc.vehicle.stages.size() > 1;
    in.function = monteCarlo ? (two ? simcore::CrsFunction::TwoStageMonte : simcore::CrsFunction::OneStageMonte)
                             : (two ? simcore::CrsFunction::TwoStageFlight : simcore::CrsFunction::OneStageFlight);
    in.iterations = doc.uncertainty().runs;
    in.shortData = true;
    QStringList out;
    for (const auto& w : simcore::writeSimulationInput(path.toStdString(), in))
        out << QString::fromStdString(w);
    return out;
}

} // namespace app
