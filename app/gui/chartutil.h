#pragma once
// Emptying a QChart before it is filled again: removeAllSeries() deletes the
// series, but removeAxis() only hands an axis back to the caller, who must
// delete it (the ASan run of the GUI tests found them leaking).
#include <QtCharts/QAbstractAxis>
#include <QtCharts/QChart>

namespace app {

inline void clearChart(QChart* chart)
{
    chart->removeAllSeries();
    for (QAbstractAxis* a : chart->axes()) {
        chart->removeAxis(a);
        delete a;
    }
}

} // namespace app
