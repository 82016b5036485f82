#pragma once
// Exports of a run's outcome: the paper's trajectory CSV, the original
// output XML, the summary JSON, KML of the landing ellipses and the mean
// trajectory, and PNG pictures of widgets. All writes are atomic; failures
// throw std::runtime_error naming the file.
#include <QString>

#include "designer/model/project.h"
#include "runner.h"

class QWidget;

namespace app {

class Document;

void writeTrajectoryCsv(const RunOutcome& o, const QString& path);
void writeOutputXml(const RunOutcome& o, const QString& path);
/// The run summary of `rocketsim-cli run ... --summary` (one schema,
/// docs/cli.md; designer/results/run_summary.h) of an outcome flown from
/// `doc`'s project.
QByteArray summaryJson(const RunOutcome& o, const Document& doc);
void writeSummaryJson(const RunOutcome& o, const Document& doc, const QString& path);
/// KML of the landing ellipses and the mean trajectory, placed at the
/// launch site's position (`siteAltitude`: m above sea level).
void writeKml(const RunOutcome& o, const designer::GeoPosition& position, double siteAltitude, const QString& path);
/// Grab a widget (QOpenGLWidget: its framebuffer) to a PNG.
void writeWidgetPng(QWidget* w, const QString& path);

} // namespace app
