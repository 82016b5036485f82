// Wind profile (FROM-vector against altitude) plus the dispersion's offset.
#include "simcore/flight/models.h"

namespace simcore {

namespace {

/// Linear interpolation in (x, y) with a walking hint, clamped.
inline double lerpHint(const std::vector<double>& x, const std::vector<double>& y, double q, std::size_t& hint)
{
    const std::size_t n = x.size();
    if (y.empty())
        return 0.0;
    if (n == 1 || q <= x.front())
        return y.front();
    if (q >= x.back())
        return y[n - 1];
    std::size_t i = hint < n - 1 ? hint : 0;
    while (i + 1 < n - 1 && q >= x[i + 1])
        ++i;
    while (i > 0 && q < x[i])
        --i;
    hint = i;
    const double f = (q - x[i]) / (x[i + 1] - x[i]);
    return y[i] + f * (y[i + 1] - y[i]);
}

} // namespace

WindModel::WindModel(const WindProfile& profile, const Dispersion& d) : profile_(&profile), disp_(&d)
{
    hasProfile_ = !profile.altitude.empty();
    hasOffset_ = !d.windOffsetAltitude.empty();
    none_ = !hasProfile_ && !hasOffset_;
    if (hasProfile_) {
        bool allZero = true;
        for (std::size_t i = 0; i < profile.altitude.size(); ++i) {
            const double e = i < profile.east.size() ? profile.east[i] : 0.0;
            const double n = i < profile.north.size() ? profile.north[i] : 0.0;
            const double u = i < profile.up.size() ? profile.up[i] : 0.0;
            if (e != 0.0 || n != 0.0 || u != 0.0)
                allZero = false;
        }
        if (allZero)
            hasProfile_ = false;
    }
    if (hasOffset_) {
        bool allZero = true;
        for (std::size_t i = 0; i < d.windOffsetAltitude.size(); ++i) {
            const double e = i < d.windOffsetEast.size() ? d.windOffsetEast[i] : 0.0;
            const double n = i < d.windOffsetNorth.size() ? d.windOffsetNorth[i] : 0.0;
            if (e != 0.0 || n != 0.0)
                allZero = false;
        }
        if (allZero)
            hasOffset_ = false;
    }
    none_ = !hasProfile_ && !hasOffset_;
}

Eigen::Vector3d WindModel::at(double z) const
{
    Eigen::Vector3d w = Eigen::Vector3d::Zero();
    if (none_)
        return w;
    if (hasProfile_) {
        const auto& p = *profile_;
        // One hint for the three columns (same altitude grid): evaluate the
        // first, then reuse the interval.
        std::size_t h = hint_;
        w.x() = lerpHint(p.altitude, p.east, z, h);
        std::size_t h2 = h;
        w.y() = p.north.empty() ? 0.0 : lerpHint(p.altitude, p.north, z, h2);
        h2 = h;
        w.z() = p.up.empty() ? 0.0 : lerpHint(p.altitude, p.up, z, h2);
        hint_ = h;
    }
    if (hasOffset_) {
        const auto& d = *disp_;
        std::size_t h = hintOffset_;
        w.x() += d.windOffsetEast.empty() ? 0.0 : lerpHint(d.windOffsetAltitude, d.windOffsetEast, z, h);
        std::size_t h2 = h;
        w.y() += d.windOffsetNorth.empty() ? 0.0 : lerpHint(d.windOffsetAltitude, d.windOffsetNorth, z, h2);
        hintOffset_ = h;
    }
    return w;
}

} // namespace simcore
