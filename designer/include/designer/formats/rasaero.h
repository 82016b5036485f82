#pragma once
// RASAero II design files (.CDX1, <RASAeroDocument> FileVersion 2): import
// and export. RASAero stores lengths in inches, weights in lb, altitudes
// and rod lengths in ft, wind in mph, temperatures in degrees F. It has no
// component masses: the weight and CG of each stack are given per stored
// simulation (SustainerLaunchWt/CG, Booster1LaunchWt/CG, ... with the
// motors). The importer therefore gives the parts no mass of their own and
// puts each stage's weight less its motor into one mass component spread
// over the stage, at the CG that makes the stack's CG the file's. Without a
// simulation the parts get the default materials (a warning says so).
//
// Outline: nose cone, body tubes (launch lug, rail guides, one fin set),
// transitions, fin cans (a wider sleeve over the aft end of the tube before
// it: carried as that tube shortened, a conical shoulder and a tube of the
// fin can's diameter), boattails, boosters (each a stage: shoulder,
// tube, boattail). A boattail followed by a booster is recessed into it in
// RASAero and is not part of the stacked outline (warning).
#include <string>
#include <vector>

#include "designer/formats/foreign_design.h"

namespace designer {

class MotorDatabase;

/// Import a .CDX1 file; motors of the stored simulations are looked up in
/// `motors` (nullptr = MotorDatabase::standard()). Throws ForeignFileError
/// for files that cannot be read.
ForeignImport importRasAero(const std::string& path, const MotorDatabase* motors = nullptr);
/// Same from the bytes of a file (`name` is used in messages).
ForeignImport importRasAeroData(
    const std::string& data, const std::string& name, const MotorDatabase* motors = nullptr);

struct RasAeroExportOptions {
    simcore::LaunchSite site; ///< rod length, angle and site altitude are written
    double windSpeed = 0.0;   ///< m/s
};

/// The .CDX1 document of `rocket`: its outline, fins, launch lugs and rail
/// guides, the first two recovery devices, the launch site and one
/// simulation with the mounted motors and the stacks' lift-off weight and
/// CG. What the format cannot hold (a second fin set on a tube, inner parts
/// other than mass, freeform fins, clusters, ...) is listed in `warnings`.
std::string rasAeroDocument(
    const Rocket& rocket, const RasAeroExportOptions& options, std::vector<std::string>* warnings = nullptr);
/// Write rasAeroDocument() to `path` atomically; throws std::runtime_error naming the file.
void saveRasAero(const std::string& path, const Rocket& rocket, const RasAeroExportOptions& options,
    std::vector<std::string>* warnings = nullptr);

} // namespace designer
