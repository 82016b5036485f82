#include "designfigures.h"

#include <QCoreApplication>
#include <cmath>

#include "designer/physics/aero.h"
#include "designer/physics/geometry.h"
#include "designer/physics/mass.h"
#include "designer/physics/vehicle_tables.h"

namespace app {

DesignFigures designFigures(const designer::Rocket& r)
{
    DesignFigures f;
    f.length = designer::rocketLength(r);
    f.maxDiameter = 2.0 * designer::maxBodyRadius(r);
    if (f.length <= 0.0 || f.maxDiameter <= 0.0) {
        f.problem = QCoreApplication::translate("app::VehicleBuilder", "add a nose cone and a body tube");
        return f;
    }
    try {
        const designer::LiftoffSummary l = designer::liftoffSummary(r);
        f.mass = l.mass;
        f.cg = l.cg;
        f.cp = l.cp;
        f.cna = l.cna;
        f.margin = l.margin;
        f.valid = f.mass > 0.0 && std::isfinite(f.margin) && f.cna > 0.0;
        if (!f.valid)
            f.problem = QCoreApplication::translate("app::VehicleBuilder", "no mass or no lift");
    } catch (const std::exception& e) {
        f.problem = QString::fromStdString(e.what());
    }
    return f;
}

} // namespace app
