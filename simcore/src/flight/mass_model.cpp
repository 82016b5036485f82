// Mass, inertia, CG, thrust and jet-damping tables of one body.
#include <algorithm>

#include "simcore/flight/models.h"

namespace simcore {

MassModel::MassModel(const BodyTables& b, double thrustScale, double massScale)
{
    time_ = b.time;
    const std::size_t n = time_.size();
    data_.assign(n * kCols, 0.0);
    auto col = [&](const std::vector<double>& v, int c, double scale) {
        for (std::size_t i = 0; i < n; ++i)
            data_[i * kCols + c] = (i < v.size() ? v[i] : 0.0) * scale;
    };
    col(b.thrust, 0, thrustScale);
    col(b.mass, 1, massScale);
    col(b.ixx, 2, massScale);
    col(b.iyy, 3, massScale);
    col(b.izz, 4, massScale);
    col(b.ixy, 5, massScale);
    col(b.ixz, 6, massScale);
    col(b.iyz, 7, massScale);
    col(b.cg, 8, 1.0);
    col(b.jetDamping, 9, 1.0);
    for (std::size_t i = 0; i < n; ++i)
        if (data_[i * kCols + 5] != 0.0 || data_[i * kCols + 6] != 0.0 || data_[i * kCols + 7] != 0.0)
            products_ = true;
    if (b.burnoutTime >= 0.0) {
        burnout_ = b.burnoutTime;
    } else {
        burnout_ = -1.0;
        for (std::size_t i = n; i-- > 0;) {
            if (data_[i * kCols] > 0.0) {
                burnout_ = i + 1 < n ? time_[i + 1] : time_[i];
                break;
            }
        }
    }
}

MassModel MassModel::constant(const MassPoint& p)
{
    MassModel m;
    m.time_ = {0.0};
    m.data_ = {0.0, p.mass, p.ixx, p.iyy, p.izz, p.ixy, p.ixz, p.iyz, p.cg, p.jetDamping};
    m.products_ = p.ixy != 0.0 || p.ixz != 0.0 || p.iyz != 0.0;
    m.burnout_ = -1.0;
    return m;
}

void MassModel::eval(double t, MassPoint& o) const
{
    const std::size_t n = time_.size();
    const double* r0;
    const double* r1 = nullptr;
    double f = 0.0, dt = 0.0;
    if (n == 1 || t <= time_.front()) {
        r0 = data_.data();
    } else if (t >= time_.back()) {
        r0 = data_.data() + (n - 1) * kCols;
    } else {
        std::size_t i = hint_ < n - 1 ? hint_ : 0;
        while (i + 1 < n - 1 && t >= time_[i + 1])
            ++i;
        while (i > 0 && t < time_[i])
            --i;
        hint_ = i;
        dt = time_[i + 1] - time_[i];
        f = (t - time_[i]) / dt;
        r0 = data_.data() + i * kCols;
        r1 = r0 + kCols;
    }
    if (!r1) {
        o.thrust = r0[0];
        o.mass = r0[1];
        o.ixx = r0[2];
        o.iyy = r0[3];
        o.izz = r0[4];
        o.ixy = r0[5];
        o.ixz = r0[6];
        o.iyz = r0[7];
        o.cg = r0[8];
        o.jetDamping = r0[9];
        o.massRate = 0.0;
        return;
    }
    double v[kCols];
    for (int c = 0; c < kCols; ++c)
        v[c] = r0[c] + f * (r1[c] - r0[c]);
    o.thrust = v[0];
    o.mass = v[1];
    o.ixx = v[2];
    o.iyy = v[3];
    o.izz = v[4];
    o.ixy = v[5];
    o.ixz = v[6];
    o.iyz = v[7];
    o.cg = v[8];
    o.jetDamping = v[9];
    o.massRate = (r1[1] - r0[1]) / dt;
}

} // namespace simcore
