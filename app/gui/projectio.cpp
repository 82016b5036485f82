#include "projectio.h"

#include <QCoreApplication>
#include <QFileInfo>
#include <cmath>
#include <stdexcept>

#include <tinyxml2.h>

#include "designer/formats/design_file.h"
#include "designer/formats/open_input.h"
#include "designer/formats/ork_import.h"
#include "designer/formats/rasaero.h"
#include "fileio.h"
#include "document.h"
#include "simcore/formats/crs_io.h"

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

ProjectData loadForeign(const QString& path)
{
    // RockSim and RASAero II through the one way in: the first stored
    // simulation's motors, rail and site.
    designer::OpenedInput in = designer::openInput(path.toStdString());
    ProjectData p;
    p.rocket.rocket = in.project.rocket;
    p.site.site = in.project.site;
    if (!in.project.wind.empty())
        p.wind = in.project.wind;
    for (const auto& w : in.warnings)
        p.warnings << QString::fromStdString(w);
    p.keepPath = false;
    return p;
}

void exportRasAero(const Document& doc, const QString& path, QStringList* warnings)
{
    if (doc.rocket().useImportedTables)
        throw std::runtime_error(
            path.toStdString() + ": the vehicle tables imported from the original system are not a component design");
    designer::RasAeroExportOptions opt;
    opt.site = doc.site().site;
    std::vector<std::string> w;
    designer::saveRasAero(path.toStdString(), doc.rocket().rocket, opt, &w);
    if (warnings)
        for (const auto& x : w)
            *warnings << QString::fromStdString(x);
}

namespace {

using Field = simcore::NormalInput simcore::UncertaintySpec::*;
const std::pair<const char*, Field> kInputs[] = {
    {"cd", &simcore::UncertaintySpec::cd},
    {"cp", &simcore::UncertaintySpec::cp},
    {"cn", &simcore::UncertaintySpec::cn},
    {"firstChute", &simcore::UncertaintySpec::firstChute},
    {"otherChutes", &simcore::UncertaintySpec::otherChutes},
    {"thrust", &simcore::UncertaintySpec::thrust},
    {"declinationDeg", &simcore::UncertaintySpec::declinationDeg},
    {"azimuthDeg", &simcore::UncertaintySpec::azimuthDeg},
    {"mass", &simcore::UncertaintySpec::mass},
    {"windSpeed", &simcore::UncertaintySpec::windSpeed},
    {"windDirectionDeg", &simcore::UncertaintySpec::windDirectionDeg},
};

bool sameInput(const simcore::NormalInput& a, const simcore::NormalInput& b)
{
    return a.sigma == b.sigma && a.truncated == b.truncated && a.bound == b.bound;
}

// The GUI's extras that the design file has no element for (the launch
// site's geographic position, the ensemble's run count and seed) are kept
// as extra attributes / an extra element, which the designer's reader
// ignores: <LaunchSite latitudeDeg= longitudeDeg=> and <GuiEnsemble runs= seed=>.
std::string addGuiExtras(const std::string& xml, const SiteSettings& site, const UncertaintySettings& u)
{
    tinyxml2::XMLDocument doc;
    if (doc.Parse(xml.c_str()) != tinyxml2::XML_SUCCESS || !doc.RootElement())
        return xml;
    auto* root = doc.RootElement();
    if (auto* ls = root->FirstChildElement("LaunchSite")) {
        ls->SetAttribute("latitudeDeg", site.latitudeDeg);
        ls->SetAttribute("longitudeDeg", site.longitudeDeg);
    }
    auto* e = doc.NewElement("GuiEnsemble");
    e->SetAttribute("runs", u.runs);
    e->SetAttribute("seed", std::to_string(u.seed).c_str());
    root->InsertEndChild(e);
    tinyxml2::XMLPrinter printer;
    doc.Print(&printer);
    return printer.CStr();
}

void readGuiExtras(const std::string& path, ProjectData& p)
{
    tinyxml2::XMLDocument doc;
    if (doc.LoadFile(path.c_str()) != tinyxml2::XML_SUCCESS || !doc.RootElement())
        return;
    auto* root = doc.RootElement();
    // The designer's reader has checked everything else; these attributes
    // are the GUI's own, so they get the same treatment here: a value out
    // of range is an error naming the file, line and attribute.
    auto bad = [&](const tinyxml2::XMLElement* e, const char* attr, const std::string& why) {
        throw std::runtime_error(path + ":" + std::to_string(e->GetLineNum()) + ": element <" + e->Name() +
            ">: attribute '" + attr + "' " + why);
    };
    auto angle = [&](const tinyxml2::XMLElement* e, const char* attr, double limit, double* out) {
        if (!e->Attribute(attr))
            return;
        double v = 0.0;
        if (e->QueryDoubleAttribute(attr, &v) != tinyxml2::XML_SUCCESS || !std::isfinite(v) || std::abs(v) > limit)
            bad(e, attr, "must be a number from -" + std::to_string(int(limit)) + " to " + std::to_string(int(limit)));
        *out = v;
    };
    if (auto* ls = root->FirstChildElement("LaunchSite")) {
        angle(ls, "latitudeDeg", 90.0, &p.site.latitudeDeg);
        angle(ls, "longitudeDeg", 180.0, &p.site.longitudeDeg);
    }
    if (auto* e = root->FirstChildElement("GuiEnsemble")) {
        int runs = p.uncertainty.runs;
        if (e->Attribute("runs") &&
            (e->QueryIntAttribute("runs", &runs) != tinyxml2::XML_SUCCESS || runs < 1 || runs > 1000000))
            bad(e, "runs", "must be a whole number from 1 to 1000000");
        p.uncertainty.runs = runs;
        if (const char* seed = e->Attribute("seed"))
            p.uncertainty.seed = QByteArray(seed).toULongLong();
    }
}

} // namespace

ProjectData loadDesign(const QString& path)
{
    const designer::Design d = designer::loadDesign(path.toStdString());
    ProjectData p;
    p.rocket.rocket = d.rocket;
    p.site.site = d.site;
    p.site.maxTime = d.settings.maxTime;
    p.site.massFlow = d.settings.massFlow;
    p.atmosphere = d.atmosphere;
    p.wind = d.wind;
    if (d.hasUncertainty)
        p.uncertainty.spec = d.uncertainty;
    if (d.windModel == designer::WindModelSource::None)
        p.uncertainty.spec.wind.enabled = false;
    readGuiExtras(path.toStdString(), p);
    for (const designer::Scenario& s : d.scenarios) {
        Scenario g;
        g.name = QString::fromStdString(s.name);
        g.overrideWind = s.overrideWind;
        g.wind = s.wind;
        g.parachuteFailure = s.parachuteFailure;
        g.uncertainty = p.uncertainty;
        g.overrideUncertainty = !s.inputOverrides.empty() || s.windModelScale >= 0.0;
        for (const auto& [name, input] : s.inputOverrides)
            for (const auto& [key, field] : kInputs)
                if (name == key)
                    g.uncertainty.spec.*field = input;
        if (s.windModelScale >= 0.0)
            g.uncertainty.spec.wind.scale = s.windModelScale;
        p.scenarios.push_back(g);
    }
    return p;
}

ProjectData loadProject(const QString& path)
{
    const QString ext = QFileInfo(path).suffix().toLower();
    if (!QFileInfo::exists(path))
        throw std::runtime_error(path.toStdString() + ": no such file");
    if (ext == QLatin1String("ork"))
        return loadOrk(path);
    if (ext == QLatin1String("rkt") || ext == QLatin1String("cdx1"))
        return loadForeign(path);
    if (ext == QLatin1String("xml"))
        return loadCrsInput(path);
    return loadDesign(path);
}

void saveDesign(const Document& doc, const QString& path)
{
    if (doc.rocket().useImportedTables)
        throw std::runtime_error(path.toStdString() +
            ": the vehicle tables imported from the original system are not a component design "
            "and cannot be saved as a design file; export them as SimulationInput.xml instead");
    designer::Design d;
    d.rocket = doc.rocket().rocket;
    d.site = doc.site().site;
    d.atmosphere = doc.atmosphere();
    d.wind = doc.wind();
    d.settings.maxTime = doc.site().maxTime;
    d.settings.massFlow = doc.site().massFlow;
    d.hasUncertainty = true;
    d.uncertainty = doc.uncertainty().spec;
    d.windModel =
        doc.uncertainty().spec.wind.enabled ? designer::WindModelSource::Paper : designer::WindModelSource::None;
    const simcore::UncertaintySpec& base = doc.uncertainty().spec;
    for (const Scenario& g : doc.scenarios()) {
        designer::Scenario s;
        s.name = g.name.toStdString();
        s.overrideWind = g.overrideWind;
        s.wind = g.wind;
        s.parachuteFailure = g.parachuteFailure;
        if (g.overrideUncertainty) {
            for (const auto& [key, field] : kInputs)
                if (!sameInput(g.uncertainty.spec.*field, base.*field))
                    s.inputOverrides.emplace_back(key, g.uncertainty.spec.*field);
            if (g.uncertainty.spec.wind.scale != base.wind.scale)
                s.windModelScale = g.uncertainty.spec.wind.scale;
        }
        d.scenarios.push_back(std::move(s));
    }
    const std::string xml = addGuiExtras(designer::designToXml(d), doc.site(), doc.uncertainty());
    // QSaveFile: written to a temporary and renamed on commit, so a full or
    // read-only disk leaves the old file (and the document stays modified).
    writeTextFile(path, QByteArray::fromStdString(xml));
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
    // The format has no mass-flow setting and its reader gives dP/dt = F:
    // read back, the export flies a higher burn than the design.
    if (in.sc.settings.massFlow == simcore::MassFlowForm::Velocity)
        out << QCoreApplication::translate("app::ProjectIO",
            "The original's SimulationInput.xml has no mass-flow setting: read back, it "
            "flies dP/dt = F (the original's form), the design m dv/dt = F.");
    return out;
}

} // namespace app
