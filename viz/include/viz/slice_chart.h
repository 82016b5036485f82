#pragma once
// Constant-altitude slices of sigma volumes (paper Figures 11 and 14): the
// k-sigma region's outline at one altitude for one or more scenarios, with
// each scenario's mean trajectory projected on the ground as a dashed
// line, drawn as a Qt Charts chart with equal east/north scales.
// Needs a QApplication (Qt Charts draws through the graphics view).
#include <vector>

#include <Eigen/Core>
#include <QColor>
#include <QImage>
#include <QString>

#include "simcore/statistics/statistics.h"

namespace viz {

struct SliceScenario {
    QString label;
    QColor colour;
    std::vector<simcore::Polygon2D> outline;     ///< the region's boundary loops at the altitude
    std::vector<Eigen::Vector2d> meanProjection; ///< mean trajectory, east/north
};

/// Slice a scenario's k-sigma tube at `altitude` (m) and project its mean.
SliceScenario sliceScenario(
    const simcore::TrajectoryStatistics& st, double k, double altitude, const QString& label, const QColor& colour);

/// Render the chart. The axes cover every outline (and the part of the
/// mean projections near them) with equal metres per pixel on both axes.
QImage renderSliceChart(const QString& title, const std::vector<SliceScenario>& scenarios, int width, int height);

} // namespace viz
