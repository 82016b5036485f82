// US Standard Atmosphere 1976 (to 86 km) and tabulated atmospheres.
#include <algorithm>
#include <cmath>

#include "simcore/flight/models.h"

namespace simcore {

namespace {

// US 1976 constants (NOAA/NASA/USAF 1976, section 1.2).
constexpr double kRStar = 8.31432;          // N m / (mol K)
constexpr double kM0 = 28.9644e-3;          // kg/mol
constexpr double kG0 = 9.80665;             // m/s^2 (g0')
constexpr double kGMR = kG0 * kM0 / kRStar; // K/m
constexpr double kRAir = kRStar / kM0;      // J/(kg K)

struct Layer {
    double hBase; // geopotential, m
    double lapse; // K/m
    double tBase; // molecular-scale temperature, K
    double pBase; // Pa
};

struct Layers {
    Layer l[8];
    Layers()
    {
        const double hb[8] = {0.0, 11000.0, 20000.0, 32000.0, 47000.0, 51000.0, 71000.0, 84852.0};
        const double lr[8] = {-0.0065, 0.0, 0.001, 0.0028, 0.0, -0.0028, -0.002, 0.0};
        double t = 288.15, p = 101325.0;
        for (int i = 0; i < 8; ++i) {
            l[i] = {hb[i], lr[i], t, p};
            if (i == 7)
                break;
            const double dh = hb[i + 1] - hb[i];
            const double t1 = t + lr[i] * dh;
            if (lr[i] != 0.0)
                p *= std::pow(t / t1, kGMR / lr[i]);
            else
                p *= std::exp(-kGMR * dh / t);
            t = t1;
        }
    }
};

const Layers& layers()
{
    static const Layers L;
    return L;
}

} // namespace

double geopotentialAltitude(double z) { return kUs1976EarthRadius * z / (kUs1976EarthRadius + z); }

AtmosphereState standardAtmosphere1976(double z)
{
    const Layers& L = layers();
    const double h = geopotentialAltitude(z);
    int i = 0;
    while (i < 7 && h >= L.l[i + 1].hBase)
        ++i;
    const Layer& b = L.l[i];
    const double tm = b.tBase + b.lapse * (h - b.hBase);
    double p;
    if (b.lapse != 0.0)
        p = b.pBase * std::pow(b.tBase / tm, kGMR / b.lapse);
    else
        p = b.pBase * std::exp(-kGMR * (h - b.hBase) / b.tBase);
    // Molecular-weight ratio M/M0 between 80 and 86 km (geometric): the
    // standard's Table 8 runs from 1.000000 to 0.999579; linear here.
    double mRatio = 1.0;
    if (z > 80000.0)
        mRatio = 1.0 - (1.0 - 0.999579) * std::min(1.0, (z - 80000.0) / 6000.0);
    AtmosphereState s;
    s.temperature = tm * mRatio;
    s.pressure = p;
    s.density = p / (kRAir * tm);
    s.speedOfSound = std::sqrt(kGammaAir * kRAir * tm);
    s.viscosity = sutherlandViscosity(s.temperature);
    return s;
}

AtmosphereModel::AtmosphereModel(const AtmosphereSpec& spec, double siteAltitude)
    : spec_(&spec), table_(spec.kind == AtmosphereKind::Table), siteAltitude_(siteAltitude)
{
    if (table_)
        for (std::size_t i = 0; i + 1 < spec.altitude.size(); ++i)
            inv_.push_back(1.0 / (spec.altitude[i + 1] - spec.altitude[i]));
}

AtmosphereState AtmosphereModel::at(double z) const
{
    if (!table_ || !spec_)
        return standardAtmosphere1976(siteAltitude_ + z);
    const auto& alt = spec_->altitude;
    const std::size_t n = alt.size();
    double rho, temp;
    if (n == 1 || z <= alt.front()) {
        rho = spec_->density.front();
        temp = spec_->temperature.front();
    } else if (z >= alt.back()) {
        rho = spec_->density.back();
        temp = spec_->temperature.back();
    } else {
        std::size_t i = hint_ < n - 1 ? hint_ : 0;
        while (i + 1 < n - 1 && z >= alt[i + 1])
            ++i;
        while (i > 0 && z < alt[i])
            --i;
        hint_ = i;
        const double f = (z - alt[i]) * inv_[i];
        rho = spec_->density[i] + f * (spec_->density[i + 1] - spec_->density[i]);
        temp = spec_->temperature[i] + f * (spec_->temperature[i + 1] - spec_->temperature[i]);
    }
    AtmosphereState s;
    s.temperature = temp;
    s.density = rho;
    s.pressure = rho * kGasConstantAir * temp;
    s.speedOfSound = std::sqrt(kGammaAir * kGasConstantAir * temp);
    s.viscosity = sutherlandViscosity(temp);
    return s;
}

} // namespace simcore
