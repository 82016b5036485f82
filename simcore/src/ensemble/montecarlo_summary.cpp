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

} // namespace simcore
