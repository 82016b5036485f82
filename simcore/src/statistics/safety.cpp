#include <algorithm>
#include <cmath>

#include "simcore/statistics/statistics.h"

namespace simcore {

namespace {

/// Inverse of the standard normal CDF (Acklam's rational approximation,
/// relative error < 1.2e-9), for the interval's z from a confidence.
double normalQuantile(double p)
{
    static const double a[] = {-3.969683028665376e+01, 2.209460984245205e+02, -2.759285104469687e+02,
        1.383577518672690e+02, -3.066479806614716e+01, 2.506628277459239e+00};
    static const double b[] = {-5.447609879822406e+01, 1.615858368580409e+02, -1.556989798598866e+02,
        6.680131188771972e+01, -1.328068155288572e+01};
    static const double c[] = {-7.784894002430293e-03, -3.223964580411365e-01, -2.400758277161838e+00,
        -2.549732539343734e+00, 4.374664141464968e+00, 2.938163982698783e+00};
    static const double d[] = {
        7.784695709041462e-03, 3.224671290700398e-01, 2.445134137142996e+00, 3.754408661907416e+00};
    const double pl = 0.02425;
    if (p <= 0.0)
        return -INFINITY;
    if (p >= 1.0)
        return INFINITY;
    if (p < pl) {
        const double q = std::sqrt(-2 * std::log(p));
        return (((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
            ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1);
    }
    if (p > 1 - pl) {
        const double q = std::sqrt(-2 * std::log(1 - p));
        return -(((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
            ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1);
    }
    const double q = p - 0.5, r = q * q;
    return (((((a[0] * r + a[1]) * r + a[2]) * r + a[3]) * r + a[4]) * r + a[5]) * q /
        (((((b[0] * r + b[1]) * r + b[2]) * r + b[3]) * r + b[4]) * r + 1);
}

} // namespace

ProbabilityEstimate wilsonInterval(long hits, long total, double confidence)
{
    ProbabilityEstimate e;
    e.hits = hits;
    e.total = total;
    e.confidence = confidence;
    if (total <= 0) {
        e.p = e.low = 0.0;
        e.high = 1.0;
        return e;
    }
    const double n = static_cast<double>(total);
    const double p = static_cast<double>(hits) / n;
    const double z = normalQuantile(0.5 + 0.5 * confidence);
    const double z2 = z * z;
    const double centre = (p + z2 / (2 * n)) / (1 + z2 / n);
    const double half = z / (1 + z2 / n) * std::sqrt(p * (1 - p) / n + z2 / (4 * n * n));
    e.p = p;
    e.low = std::max(0.0, centre - half);
    e.high = std::min(1.0, centre + half);
    if (hits == 0)
        e.low = 0.0;
    if (hits == total)
        e.high = 1.0;
    return e;
}

SafetyReport safetyReport(const std::vector<Eigen::Vector2d>& landings, const std::vector<Polygon2D>& zones,
    const Polygon2D* recovery, double confidence)
{
    SafetyReport r;
    const long n = static_cast<long>(landings.size());
    long any = 0;
    std::vector<long> hits(zones.size(), 0);
    long outside = 0;
    for (const auto& p : landings) {
        bool inAny = false;
        for (std::size_t z = 0; z < zones.size(); ++z)
            if (zones[z].vertices.size() >= 3 && zones[z].contains(p)) {
                ++hits[z];
                inAny = true;
            }
        any += inAny;
        if (recovery && !recovery->contains(p))
            ++outside;
    }
    for (long h : hits)
        r.insideZone.push_back(wilsonInterval(h, n, confidence));
    r.insideAnyZone = wilsonInterval(any, n, confidence);
    r.outsideRecovery = recovery ? wilsonInterval(outside, n, confidence) : wilsonInterval(0, 0, confidence);
    return r;
}

} // namespace simcore
