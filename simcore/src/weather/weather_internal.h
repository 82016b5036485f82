#pragma once
// What the weather readers share: the raw column of one (time, member) as a
// file gives it, its conversion to a WeatherProfile, and the bilinear
// stencil of a regular latitude / longitude grid.
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "simcore/core/input_error.h"
#include "simcore/weather/weather.h"

namespace simcore::weather {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// One column as read (NaN = missing). Height is geopotential height (gpm)
/// unless `geometric`. Wind as u, v (the direction the air moves TO, m/s)
/// or, when u is empty, as speed and the direction it comes FROM (deg).
struct Column {
    std::vector<double> pressure; ///< Pa
    std::vector<double> height;   ///< m (gpm, or geometric above sea level)
    bool geometric = false;
    std::vector<double> temperature; ///< K
    std::vector<double> u, v;        ///< m/s, towards east / north
    std::vector<double> speed, directionFrom;
    std::vector<double> specificHumidity; ///< kg/kg, optional
    std::vector<double> relativeHumidity; ///< %, optional
    std::vector<double> mixingRatio;      ///< kg/kg, optional
};

/// Convert a column: levels without pressure, height or temperature are
/// dropped, a missing wind is interpolated in altitude from its neighbours,
/// levels sorted by altitude (equal altitudes merged). `where` names the
/// column in errors (e.g. "2024-06-01T12:00Z member 3").
WeatherProfile buildProfile(const Column& c, const std::string& file, const std::string& where);

/// Virtual temperature (K) of air at temperature t (K) with specific humidity q (kg/kg).
double virtualTemperature(double t, double q);

/// Geometric altitude (m above sea level) of a geopotential height (gpm),
/// the inverse of simcore::geopotentialAltitude.
double geometricFromGeopotential(double h);

/// Bilinear weights of a site on a grid: value = sum w[k] f(lat[ilat[k]], lon[ilon[k]]).
struct Stencil {
    std::size_t ilat[4] = {0, 0, 0, 0};
    std::size_t ilon[4] = {0, 0, 0, 0};
    double w[4] = {0, 0, 0, 0};
};

/// The stencil of `site` on the axes (latitudes increasing or decreasing,
/// longitudes increasing in either convention, a global grid wrapping
/// around). Throws InputError naming the file when the site lies outside.
Stencil gridStencil(
    const std::vector<double>& lat, const std::vector<double>& lon, const GeoSite& site, const std::string& file);

/// Days since 1970-01-01 of a civil date (proleptic Gregorian).
std::int64_t daysFromCivil(int y, int m, int d);
/// UTC seconds of a date and time.
std::int64_t utcSeconds(int y, int mo, int d, int h, int mi, int s = 0);

/// Great-circle distance, m (spherical Earth, for the "far from the station" check).
double distanceMeters(const GeoSite& a, const GeoSite& b);

/// Readers (weather_grib.cpp, weather_netcdf.cpp, weather_text.cpp).
WeatherData readGrib(const std::string& path, const std::optional<GeoSite>& site);
WeatherData readNetcdf(const std::string& path, const std::optional<GeoSite>& site);
WeatherData parseWyoming(const std::string& text, const std::string& path);
WeatherData parseIgra2(const std::string& text, const std::string& path);
WeatherData parseOpenMeteo(const std::string& text, const std::string& path);

/// Gathers (time, member) -> profile while reading, then lays them out.
struct ProfileSet {
    struct Entry {
        std::int64_t time;
        int member;
        WeatherProfile profile;
    };
    std::vector<Entry> entries;
    /// Sort, check that every (time, member) is present, fill `d`.
    void finish(WeatherData& d) const;
};

} // namespace simcore::weather
