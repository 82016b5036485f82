#include "model.h"

namespace app {

bool sameWind(const simcore::WindProfile& a, const simcore::WindProfile& b)
{
    return a.name == b.name && a.altitude == b.altitude && a.east == b.east && a.north == b.north && a.up == b.up &&
        a.density == b.density && a.temperature == b.temperature;
}

bool sameAtmosphere(const simcore::AtmosphereSpec& a, const simcore::AtmosphereSpec& b)
{
    return a.kind == b.kind && a.altitude == b.altitude && a.density == b.density && a.temperature == b.temperature;
}

simcore::WindProfile defaultWind()
{
    // The original's wpNtherly01 profile (light northerly wind, paper Fig. 5).
    simcore::WindProfile w;
    w.name = "wpNtherly01";
    w.altitude = {0.0, 304.88, 609.76, 1524.4, 3048.8, 5487.84, 7317.12};
    w.east = {0.0, -1.1175, -2.10021300745651, -0.388103677085589, 0.0, 0.0, 0.0};
    w.north = {0.0, 1.93556677745822, -0.76441502033287, 2.20104532798228, 6.705, 13.41, 15.645};
    w.up = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
    return w;
}

} // namespace app
