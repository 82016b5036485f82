// GRIB (editions 2 and 1) forecasts and analyses on isobaric levels, read
// with ecCodes: only the four grid points around the site are decoded from
// each message (codes_get_double_elements), so a global 0.25 deg file costs
// little more than reading it.
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>

#include <eccodes.h>

#include "weather_internal.h"

namespace simcore::weather {

namespace {

struct Values {
    double gh = kNaN, z = kNaN, t = kNaN, u = kNaN, v = kNaN, r = kNaN, q = kNaN;
};

std::string getString(codes_handle* h, const char* key)
{
    char buf[256] = {};
    std::size_t len = sizeof buf;
    if (codes_get_string(h, key, buf, &len) != 0)
        return {};
    return buf;
}

long getLong(codes_handle* h, const char* key, long fallback = 0)
{
    long v = fallback;
    if (codes_get_long(h, key, &v) != 0)
        return fallback;
    return v;
}

double getDouble(codes_handle* h, const char* key, double fallback = kNaN)
{
    double v = fallback;
    if (codes_get_double(h, key, &v) != 0)
        return fallback;
    return v;
}

} // namespace

WeatherData readGrib(const std::string& path, const std::optional<GeoSite>& site)
{
    WeatherData d;
    d.file = path;
    d.format = "GRIB";
    if (!site)
        throw InputError(path, 0, "", "a gridded file needs the launch site's latitude and longitude (--site LAT,LON)");
    d.site = *site;
    std::unique_ptr<FILE, int (*)(FILE*)> f(std::fopen(path.c_str(), "rb"), &std::fclose);
    if (!f)
        throw InputError(path, 0, "", "cannot open the file");

    std::map<std::pair<std::int64_t, int>, std::map<double, Values>> cols;
    std::map<std::string, Stencil> stencils; // by grid description
    int index = 0, isobaric = 0;
    bool haveHeight = false, haveT = false, haveU = false, haveV = false;
    for (;;) {
        int err = 0;
        codes_handle* raw = codes_handle_new_from_file(nullptr, f.get(), PRODUCT_GRIB, &err);
        if (!raw) {
            if (err != 0)
                throw InputError(path, 0, "",
                    "message " + std::to_string(index + 1) + ": not a readable GRIB message (" +
                        codes_get_error_message(err) + ")");
            break;
        }
        std::unique_ptr<codes_handle, int (*)(codes_handle*)> h(raw, &codes_handle_delete);
        ++index;
        const std::string where = "message " + std::to_string(index);
        const std::string level = getString(h.get(), "typeOfLevel");
        double p = 0.0;
        if (level == "isobaricInhPa")
            p = getDouble(h.get(), "level") * 100.0;
        else if (level == "isobaricInPa")
            p = getDouble(h.get(), "level");
        else
            continue; // surface fields and the like
        const std::string name = getString(h.get(), "shortName");
        if (name != "u" && name != "v" && name != "t" && name != "gh" && name != "z" && name != "r" && name != "q")
            continue;
        ++isobaric;
        const std::string grid = getString(h.get(), "gridType");
        if (grid != "regular_ll")
            throw InputError(path, 0, "",
                where + " (" + name + "): grid type '" + grid + "' (only regular latitude/longitude grids are read)");
        if (getLong(h.get(), "iScansNegatively") != 0 || getLong(h.get(), "jPointsAreConsecutive") != 0)
            throw InputError(path, 0, "", where + ": scanning mode not supported (i must scan east, rows first)");
        const long ni = getLong(h.get(), "Ni"), nj = getLong(h.get(), "Nj");
        const double lat1 = getDouble(h.get(), "latitudeOfFirstGridPointInDegrees");
        const double lat2 = getDouble(h.get(), "latitudeOfLastGridPointInDegrees");
        const double lon1 = getDouble(h.get(), "longitudeOfFirstGridPointInDegrees");
        const double lon2 = getDouble(h.get(), "longitudeOfLastGridPointInDegrees");
        if (ni < 1 || nj < 1 || !std::isfinite(lat1 + lat2 + lon1 + lon2))
            throw InputError(path, 0, "", where + ": the grid's size or corners are missing");
        char key[160];
        std::snprintf(key, sizeof key, "%ld %ld %.6f %.6f %.6f %.6f", ni, nj, lat1, lat2, lon1, lon2);
        auto it = stencils.find(key);
        if (it == stencils.end()) {
            std::vector<double> lat(static_cast<std::size_t>(nj)), lon(static_cast<std::size_t>(ni));
            for (long j = 0; j < nj; ++j)
                lat[static_cast<std::size_t>(j)] = nj > 1 ? lat1 + (lat2 - lat1) * j / (nj - 1) : lat1;
            // The last longitude may be given in the other convention (a
            // -180..180 grid stored as 180 .. 179.75): the span is east of the first.
            double span = std::fmod(lon2 - lon1 + 720.0, 360.0);
            if (ni > 1 && span == 0.0)
                span = 360.0;
            for (long i = 0; i < ni; ++i)
                lon[static_cast<std::size_t>(i)] = ni > 1 ? lon1 + span * i / (ni - 1) : lon1;
            it = stencils.emplace(key, gridStencil(lat, lon, *site, path)).first;
        }
        const Stencil& s = it->second;
        int idx[4];
        for (int k = 0; k < 4; ++k)
            idx[k] = static_cast<int>(static_cast<long>(s.ilat[k]) * ni + static_cast<long>(s.ilon[k]));
        double vals[4];
        if ((err = codes_get_double_elements(h.get(), "values", idx, 4, vals)) != 0)
            throw InputError(path, 0, "", where + ": cannot decode the values (" + codes_get_error_message(err) + ")");
        const bool bitmap = getLong(h.get(), "bitmapPresent") != 0;
        const double missing = getDouble(h.get(), "missingValue", 9999.0);
        double value = 0.0;
        for (int k = 0; k < 4; ++k) {
            if (s.w[k] == 0.0)
                continue;
            if (bitmap && vals[k] == missing) {
                value = kNaN;
                break;
            }
            value += s.w[k] * vals[k];
        }
        const long date = getLong(h.get(), "validityDate"), time = getLong(h.get(), "validityTime");
        const std::int64_t t = utcSeconds(static_cast<int>(date / 10000), static_cast<int>(date / 100 % 100),
            static_cast<int>(date % 100), static_cast<int>(time / 100), static_cast<int>(time % 100));
        const int member = codes_is_defined(h.get(), "perturbationNumber")
            ? static_cast<int>(getLong(h.get(), "perturbationNumber"))
            : 0;
        Values& v = cols[{t, member}][p];
        if (name == "gh")
            v.gh = value, haveHeight = true;
        else if (name == "z")
            v.z = value, haveHeight = true;
        else if (name == "t")
            v.t = value, haveT = true;
        else if (name == "u")
            v.u = value, haveU = true;
        else if (name == "v")
            v.v = value, haveV = true;
        else if (name == "r")
            v.r = value;
        else if (name == "q")
            v.q = value;
    }
    if (index == 0)
        throw InputError(path, 0, "", "no GRIB message in the file");
    if (isobaric == 0)
        throw InputError(path, 0, "", "no u, v, t, gh or z field on pressure levels in the file");
    std::string missing;
    if (!haveHeight)
        missing += " geopotential height (gh) or geopotential (z),";
    if (!haveT)
        missing += " temperature (t),";
    if (!haveU)
        missing += " u wind (u),";
    if (!haveV)
        missing += " v wind (v),";
    if (!missing.empty()) {
        missing.pop_back();
        throw InputError(path, 0, "", "missing on pressure levels:" + missing);
    }

    ProfileSet set;
    for (const auto& [tm, levels] : cols) {
        Column c;
        for (const auto& [p, v] : levels) {
            c.pressure.push_back(p);
            // z is geopotential (m^2/s^2): over g0 it is the geopotential height.
            c.height.push_back(std::isfinite(v.gh) ? v.gh : v.z / 9.80665);
            c.temperature.push_back(v.t);
            c.u.push_back(v.u);
            c.v.push_back(v.v);
            c.relativeHumidity.push_back(v.r);
            c.specificHumidity.push_back(v.q);
        }
        const std::string where = formatUtcTime(tm.first) + " member " + std::to_string(tm.second);
        set.entries.push_back({tm.first, tm.second, buildProfile(c, path, where)});
    }
    set.finish(d);
    return d;
}

} // namespace simcore::weather
