#include <cmath>
#include <sstream>

#include "simcore/ensemble/montecarlo.h"
#include "simcore/statistics/statistics.h"
#include "simcore/statistics/voxel.h"

namespace simcore {

namespace {

Json quantityJson(const QuantityStats& q)
{
    Json j = Json::object();
    j["mean"] = q.mean;
    j["std"] = q.std;
    j["p05"] = q.p05;
    j["p50"] = q.p50;
    j["p95"] = q.p95;
    j["min"] = q.min;
    j["max"] = q.max;
    j["count"] = q.count;
    return j;
}

/// Pearson correlation; NaN if either side has no spread.
double correlation(const std::vector<double>& x, const std::vector<double>& y)
{
    const std::size_t n = x.size();
    if (n < 3)
        return std::nan("");
    double mx = 0, my = 0;
    for (std::size_t i = 0; i < n; ++i) {
        mx += x[i];
        my += y[i];
    }
    mx /= static_cast<double>(n);
    my /= static_cast<double>(n);
    double sxy = 0, sxx = 0, syy = 0;
    for (std::size_t i = 0; i < n; ++i) {
        sxy += (x[i] - mx) * (y[i] - my);
        sxx += (x[i] - mx) * (x[i] - mx);
        syy += (y[i] - my) * (y[i] - my);
    }
    if (sxx <= 0.0 || syy <= 0.0)
        return std::nan("");
    return sxy / std::sqrt(sxx * syy);
}

/// Correlation of each drawn scalar input with the main outcomes over the
/// successful dispersed runs: which uncertainty drives what. Inputs that
/// were not drawn (no spread) are left out.
Json sensitivityJson(const EnsembleResult& r)
{
    struct In {
        const char* name;
        double SampledInputs::*field;
    };
    const In inputs[] = {{"cd", &SampledInputs::cd}, {"cp", &SampledInputs::cp}, {"cn", &SampledInputs::cn},
        {"first_chute", &SampledInputs::firstChute}, {"other_chutes", &SampledInputs::otherChutes},
        {"thrust", &SampledInputs::thrust}, {"mass", &SampledInputs::mass},
        {"declination_deg", &SampledInputs::declinationDeg}, {"azimuth_deg", &SampledInputs::azimuthDeg},
        {"wind_speed", &SampledInputs::windSpeed}, {"wind_direction_deg", &SampledInputs::windDirectionDeg}};
    std::vector<const RunRecord*> use;
    for (const RunRecord& rec : r.runs)
        if (rec.ok() && rec.run != 0)
            use.push_back(&rec);
    std::vector<double> apogee, east, north, time;
    for (const RunRecord* rec : use) {
        apogee.push_back(rec->summary.apogee);
        east.push_back(rec->summary.landingEast);
        north.push_back(rec->summary.landingNorth);
        time.push_back(rec->summary.landingTime);
    }
    Json out = Json::object();
    for (const In& in : inputs) {
        std::vector<double> x;
        for (const RunRecord* rec : use)
            x.push_back(rec->inputs.*(in.field));
        const double ra = correlation(x, apogee);
        if (!std::isfinite(ra))
            continue;
        Json o = Json::object();
        o["apogee_m"] = ra;
        o["landing_east_m"] = correlation(x, east);
        o["landing_north_m"] = correlation(x, north);
        o["landing_time_s"] = correlation(x, time);
        out[in.name] = std::move(o);
    }
    return out;
}

} // namespace

Json ensembleSummaryJson(const EnsembleResult& r)
{
    std::vector<double> apogee, east, north, time;
    std::vector<Eigen::Vector2d> land;
    Json failed = Json::array();
    for (const RunRecord& rec : r.runs) {
        if (!rec.ok()) {
            Json f = Json::object();
            f["run"] = rec.run;
            f["reason"] = rec.failureReason;
            failed.push(std::move(f));
            continue;
        }
        apogee.push_back(rec.summary.apogee);
        east.push_back(rec.summary.landingEast);
        north.push_back(rec.summary.landingNorth);
        time.push_back(rec.summary.landingTime);
        land.emplace_back(rec.summary.landingEast, rec.summary.landingNorth);
    }
    Json j = Json::object();
    j["completed"] = r.completed;
    j["failed_count"] = r.failed;
    j["cancelled"] = r.cancelled;
    Json e = Json::object();
    e["apogee_m"] = quantityJson(quantityStats(apogee));
    e["landing_east_m"] = quantityJson(quantityStats(east));
    e["landing_north_m"] = quantityJson(quantityStats(north));
    e["landing_time_s"] = quantityJson(quantityStats(time));
    const LandingStatistics ls = landingStatistics(land);
    e["landing_range_m"] = quantityJson(ls.range); // distance from the launch site
    j["ensemble"] = std::move(e);

    Json el = Json::object();
    el["count"] = ls.count;
    el["mean_east_m"] = ls.mean.x();
    el["mean_north_m"] = ls.mean.y();
    el["cov_ee_m2"] = ls.covariance(0, 0);
    el["cov_en_m2"] = ls.covariance(0, 1);
    el["cov_nn_m2"] = ls.covariance(1, 1);
    if (!ls.ellipses.empty()) {
        el["angle_deg"] = ls.ellipses[0].angleDeg;
        el["azimuth_deg"] = ls.ellipses[0].azimuthDeg;
        for (const DispersionEllipse& d : ls.ellipses) {
            Json s = Json::object();
            s["semi_major_m"] = d.semiMajor;
            s["semi_minor_m"] = d.semiMinor;
            s["probability"] = d.probability;
            el["sigma" + std::to_string(static_cast<int>(d.k))] = std::move(s);
        }
    }
    j["landing_ellipse"] = std::move(el);
    j["failed"] = std::move(failed);
    j["sensitivity"] = sensitivityJson(r);
    return j;
}

Json comparisonJson(const std::vector<VoxelComparison>& rows)
{
    Json blocks = Json::object();
    for (const VoxelComparison& c : rows) {
        std::ostringstream key;
        key << c.block;
        Json o = Json::object();
        o["added_pct"] = c.addedPct;
        o["removed_pct"] = c.removedPct;
        o["unchanged_pct"] = c.unchangedPct;
        o["first_cells"] = c.first;
        o["second_cells"] = c.second;
        o["added"] = c.added;
        o["removed"] = c.removed;
        o["unchanged"] = c.unchanged;
        blocks[key.str()] = std::move(o);
    }
    Json j = Json::object();
    j["blocks"] = std::move(blocks);
    return j;
}

// ------------------------------------------------------------ the nominal flight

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

Json nominalSummaryJson(const FlightResult& r)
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

} // namespace simcore
