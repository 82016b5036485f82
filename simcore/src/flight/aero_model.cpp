// Aerodynamic coefficients of one body: axial drag, normal-force slope,
// centre of pressure, optional pitch damping, with the dispersion scales.
#include <algorithm>
#include <cmath>
#include <numbers>

#include "simcore/flight/models.h"

namespace simcore {

namespace {

inline void axisHint(
    const std::vector<double>& a, const double* inv, double q, std::size_t& h, std::size_t& i, double& f)
{
    const std::size_t n = a.size();
    if (n < 2 || q <= a.front()) {
        i = 0;
        f = 0.0;
        return;
    }
    if (q >= a.back()) {
        i = n - 2;
        f = 1.0;
        return;
    }
    std::size_t k = h < n - 1 ? h : 0;
    while (k + 1 < n - 1 && q >= a[k + 1])
        ++k;
    while (k > 0 && q < a[k])
        --k;
    h = k;
    i = k;
    f = inv ? (q - a[k]) * inv[k] : (q - a[k]) / (a[k + 1] - a[k]);
}

/// Bilinear lookup with hints and optional precomputed inverse spacings.
inline double bilinear(
    const Table2D& t, const double* invX, const double* invY, double xq, double yq, std::size_t* hx, std::size_t* hy)
{
    const std::size_t nx = t.x.size(), ny = t.y.size();
    if (t.z.empty())
        return 0.0;
    std::size_t i = 0, j = 0;
    double fx = 0.0, fy = 0.0;
    axisHint(t.x, invX, xq, *hx, i, fx);
    axisHint(t.y, invY, yq, *hy, j, fy);
    const std::size_t i1 = nx > 1 ? i + 1 : i, j1 = ny > 1 ? j + 1 : j;
    const double z00 = t.z[i * ny + j], z01 = t.z[i * ny + j1];
    const double z10 = t.z[i1 * ny + j], z11 = t.z[i1 * ny + j1];
    return (1 - fx) * ((1 - fy) * z00 + fy * z01) + fx * ((1 - fy) * z10 + fy * z11);
}

inline double eval1(const Table1D& t, double q, std::size_t& h) { return t.eval(q, &h); }

} // namespace

double evalTable2D(const Table2D& t, double xq, double yq, std::size_t* hx, std::size_t* hy)
{
    return bilinear(t, nullptr, nullptr, xq, yq, hx, hy);
}

AeroModel::AeroModel(const BodyTables& b, const Dispersion& d)
    : b_(&b), cdScale_(d.cdScale), cnScale_(d.cnScale), cpScale_(d.cpScale)
{
    area_ = b.refArea;
    length_ = b.refLength;
    diameter_ = b.refDiameter > 0.0 ? b.refDiameter : std::sqrt(4.0 * std::max(0.0, b.refArea) / std::numbers::pi);
    useAlphaRe_ = !b.cdAlphaRe.empty();
    machFactor_ = !b.cdMachFactor.empty();
    // A single-point CNa (the original's intab3 scalar) gets the original's
    // compressibility factor, as the original applied it to CN too; a CNa
    // tabulated against Mach is taken as already compressible.
    scalarCn_ = b.cnAlpha.size() == 1 && !machFactor_;
    for (std::size_t i = 0; i + 1 < b.cdAlphaRe.x.size(); ++i)
        invA_.push_back(1.0 / (b.cdAlphaRe.x[i + 1] - b.cdAlphaRe.x[i]));
    for (std::size_t i = 0; i + 1 < b.cdAlphaRe.y.size(); ++i)
        invR_.push_back(1.0 / (b.cdAlphaRe.y[i + 1] - b.cdAlphaRe.y[i]));
}

double AeroModel::axialCd(double alpha, double re, double mach, bool powered) const
{
    const BodyTables& b = *b_;
    double cd;
    if (useAlphaRe_) {
        cd = bilinear(b.cdAlphaRe, invA_.empty() ? nullptr : invA_.data(), invR_.empty() ? nullptr : invR_.data(),
            alpha, re, &hA_, &hR_);
        cd *= machFactor_ ? eval1(b.cdMachFactor, mach, hM1_) : originalCompressibility(mach);
    } else {
        const Table1D& t = (powered && !b.cdMachPowerOn.empty()) ? b.cdMachPowerOn : b.cdMach;
        cd = eval1(t, mach, powered ? hM2_ : hM3_) * (1.0 + b.cdAlphaGain * alpha * alpha);
    }
    return cd * cdScale_;
}

double AeroModel::normalSlope(double mach) const
{
    const double cn = b_->cnAlpha.size() == 1 ? b_->cnAlpha.y[0] : eval1(b_->cnAlpha, mach, hM4_);
    return cn * cnScale_ * (scalarCn_ ? originalCompressibility(mach) : 1.0);
}

double AeroModel::cp(double mach) const
{
    const double x = b_->cp.size() == 1 ? b_->cp.y[0] : eval1(b_->cp, mach, hM5_);
    return x * cpScale_;
}

double AeroModel::pitchDamping(double mach) const
{
    if (b_->pitchDamping.empty())
        return 0.0;
    std::size_t h = 0;
    return std::abs(b_->pitchDamping.eval(mach, &h));
}

} // namespace simcore
