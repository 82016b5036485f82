#pragma once
// The project's own design file (.rsim): an XML document
// <RocketSimDesign version="1"> holding a designer::Project (the rocket, the
// launch site and its position, atmosphere, wind profile, flight settings,
// the uncertainty settings and ensemble of a Monte Carlo study, named
// scenarios). Pure (de)serialisation: the model and its policies are in
// designer/model/project.h. Described in docs/formats.md, section "Design
// file".
//
// Saving is atomic and lossless: load -> save -> load gives the same model
// and the same bytes (numbers are written in their shortest exact form).
#include <string>

#include "designer/model/project.h"

namespace designer {

/// Parse / load; throws simcore::InputError "FILE:LINE: element <X>: message"
/// for malformed XML, a wrong root or version, an unknown component, a
/// missing or bad attribute (negative length, NaN, a latitude beyond 90
/// degrees, ...) or a component placed where it may not be. The older
/// desktop program's <GuiEnsemble runs= seed=> is read as <Ensemble>.
Project parseProject(const std::string& xmlText, const std::string& fileName);
Project loadProject(const std::string& path);

/// Serialise (the imported tables of a SimulationInput.xml project are not
/// part of a design file and are left out); save writes atomically
/// (simcore::AtomicFile), throws std::invalid_argument for a project with
/// imported tables and std::runtime_error on I/O failure.
std::string projectToXml(const Project& p);
void saveProject(const Project& p, const std::string& path);

/// Projects equal in everything the design file holds, field by field for
/// the rocket, scenarios, position and ensemble, and in their imported
/// tables' presence and source (fileName ignored; the uncertainty's wind
/// matrices compared through windModel).
bool sameProject(const Project& a, const Project& b);

// Older names of the above, kept while callers move over.
inline Project parseDesign(const std::string& xmlText, const std::string& fileName)
{
    return parseProject(xmlText, fileName);
}
inline Project loadDesign(const std::string& path) { return loadProject(path); }
inline std::string designToXml(const Project& p) { return projectToXml(p); }
inline void saveDesign(const Project& p, const std::string& path) { saveProject(p, path); }
inline bool sameDesign(const Project& a, const Project& b) { return sameProject(a, b); }

} // namespace designer

// Kept while callers move over: toSimulationInput moved to crs_export.h,
// examplesDirectory to resources.h.
#include "designer/formats/crs_export.h"
#include "designer/resources.h"
