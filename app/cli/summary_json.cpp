// The JSON summary of a nominal flight (keys and units in docs/cli.md).
#include "run_context.h"

namespace cli {

namespace {

const char* statusName(simcore::FlightStatus s)
{
    switch (s) {
    case simcore::FlightStatus::Ok:
        return "ok";
    case simcore::FlightStatus::Failed:
        return "failed";
    case simcore::FlightStatus::Cancelled:
        return "cancelled";
    }
    return "failed";
}

} // namespace

simcore::Json nominalSummary(const simcore::FlightResult& r)
{
    using simcore::Json;
    const simcore::FlightSummary& s = r.summary;
    Json j = Json::object();
    j["status"] = statusName(r.status);
    j["failure_reason"] = r.status == simcore::FlightStatus::Ok ? Json() : Json(r.failureReason);
    j["apogee_m"] = s.apogee;
    j["apogee_time_s"] = s.apogeeTime;
    j["max_speed_mps"] = s.maxSpeed;
    j["max_mach"] = s.maxMach;
    j["max_acceleration_mps2"] = s.maxAcceleration;
    j["rail_exit_speed_mps"] = s.railExitSpeed;
    j["rail_exit_time_s"] = s.railExitTime;
    j["burnout_time_s"] = s.burnoutTime;
    j["landing_east_m"] = s.landingEast;
    j["landing_north_m"] = s.landingNorth;
    if (s.geodetic) {
        // the site has a geodetic position (WGS84, GeographicLib LocalCartesian)
        j["landing_lat_deg"] = s.landingLatDeg;
        j["landing_lon_deg"] = s.landingLonDeg;
    }
    j["landing_time_s"] = s.landingTime;
    j["landing_speed_mps"] = s.landingSpeed;
    j["min_stability_cal"] = s.minStabilityCal;

    Json bodies = Json::array();
    for (const simcore::BodyResult& b : r.bodies) {
        Json o = Json::object();
        o["name"] = b.name;
        o["apogee_m"] = b.apogeeAltitude;
        o["apogee_time_s"] = b.apogeeTime;
        o["landed"] = b.landed;
        o["landing_time_s"] = b.landingTime;
        o["landing_east_m"] = b.landingPosition.x();
        o["landing_north_m"] = b.landingPosition.y();
        o["landing_speed_mps"] = b.landingSpeed;
        o["samples"] = static_cast<long>(b.samples.size());
        bodies.push(std::move(o));
    }
    j["bodies"] = std::move(bodies);

    Json events = Json::array();
    for (const simcore::FlightEvent& e : r.events) {
        Json o = Json::object();
        o["name"] = simcore::eventName(e.kind);
        o["time_s"] = e.time;
        o["body"] = e.body >= 0 && static_cast<std::size_t>(e.body) < r.bodies.size()
            ? Json(r.bodies[static_cast<std::size_t>(e.body)].name)
            : Json(static_cast<long>(e.body));
        if (!e.detail.empty())
            o["detail"] = e.detail;
        o["altitude_m"] = e.position.z();
        events.push(std::move(o));
    }
    j["events"] = std::move(events);

    Json warnings = Json::array();
    for (const std::string& w : r.warnings)
        warnings.push(w);
    j["warnings"] = std::move(warnings);
    j["steps"] = r.steps;
    j["rejected_steps"] = r.rejectedSteps;
    return j;
}

} // namespace cli
