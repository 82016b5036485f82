#pragma once
// The GUI's document model: plain values (copyable, comparable) so that an
// undo command can hold a before and an after snapshot of any part.
#include <QString>
#include <QVector>

#include "simcore/ensemble/uncertainty.h"
#include "simcore/flight/vehicle.h"

namespace app {

/// Launch site and rail (the paper's Figure 3), plus the geographic position
/// that KML export needs.
struct SiteSettings {
    simcore::LaunchSite site{0.0, 0.0, 0.0, 5.0, 0.0, 10.0};
    double latitudeDeg = 52.2053; ///< WGS84 latitude of the rail, degrees north
    double longitudeDeg = 0.1218; ///< WGS84 longitude, degrees east
    double maxTime = 2000.0;      ///< s, flight abandoned after this
    /// The burn's translational equation of a component design (the design
    /// file's FlightSettings massFlow): m dv/dt = F unless the file says
    /// momentum. Tables imported from a SimulationInput.xml always fly the
    /// original's dP/dt = F (Document::simulationCase).
    simcore::MassFlowForm massFlow = simcore::MassFlowForm::Velocity;
};

/// Every stochastic input of the Monte Carlo ensemble (simcore's spec:
/// Table 4 of the paper plus extensions), the run count and the seed.
struct UncertaintySettings {
    simcore::UncertaintySpec spec = simcore::UncertaintySpec::paperDefaults();
    int runs = 500;
    quint64 seed = 1;
};

/// A named variation of the base case.
struct Scenario {
    QString name;
    bool overrideWind = false; ///< fly `wind` instead of the base profile
    simcore::WindProfile wind;
    bool parachuteFailure = false; ///< no canopy opens (ballistic)
    bool overrideUncertainty = false;
    UncertaintySettings uncertainty;
};

bool sameWind(const simcore::WindProfile& a, const simcore::WindProfile& b);
bool sameAtmosphere(const simcore::AtmosphereSpec& a, const simcore::AtmosphereSpec& b);

/// The paper's light northerly wind (wpNtherly01), the default profile.
simcore::WindProfile defaultWind();

} // namespace app
