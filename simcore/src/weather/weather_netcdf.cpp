// ERA5 (and similar) pressure-level netCDF files as the Copernicus data store
// delivers them, read with the netCDF C library. Both of its layouts:
//   - until 2024: time (hours since 1900-01-01), level (hPa), latitude,
//     longitude; fields packed as shorts with scale_factor / add_offset;
//   - since 2024: valid_time (seconds since 1970-01-01), pressure_level (hPa),
//     latitude, longitude; float fields; an optional member dimension `number`.
// Only the four grid columns around the site are read.
#include <cmath>
#include <cstdio>
#include <cstring>

#include <netcdf.h>

#include "weather_internal.h"

namespace simcore::weather {

namespace {

enum Role { RTime, RLevel, RLat, RLon, RMember, RNone };

struct Nc {
    int id = -1;
    ~Nc()
    {
        if (id >= 0)
            nc_close(id);
    }
};

std::string attrText(int nc, int var, const char* name)
{
    std::size_t len = 0;
    nc_type type;
    if (nc_inq_att(nc, var, name, &type, &len) != NC_NOERR || type != NC_CHAR)
        return {};
    std::string s(len, '\0');
    nc_get_att_text(nc, var, name, s.data());
    while (!s.empty() && s.back() == '\0')
        s.pop_back();
    return s;
}

bool attrDouble(int nc, int var, const char* name, double* out)
{
    std::size_t len = 0;
    nc_type type;
    if (nc_inq_att(nc, var, name, &type, &len) != NC_NOERR || len < 1 || type == NC_CHAR || type == NC_STRING)
        return false;
    return nc_get_att_double(nc, var, name, out) == NC_NOERR;
}

/// "UNIT since YYYY-MM-DD[ HH:MM[:SS[.f]]]" -> seconds per unit and the epoch.
bool parseTimeUnits(const std::string& units, double* scale, std::int64_t* epoch)
{
    char unit[32] = {};
    int y = 0, mo = 0, d = 0, h = 0, mi = 0;
    double s = 0.0;
    const char* since = std::strstr(units.c_str(), " since ");
    if (!since || std::sscanf(units.c_str(), "%31s", unit) != 1)
        return false;
    const int n = std::sscanf(since + 7, "%d-%d-%d%*[ T]%d:%d:%lf", &y, &mo, &d, &h, &mi, &s);
    if (n < 3)
        return false;
    const std::string u = unit;
    if (u == "seconds" || u == "second" || u == "s")
        *scale = 1.0;
    else if (u == "minutes" || u == "minute")
        *scale = 60.0;
    else if (u == "hours" || u == "hour" || u == "h")
        *scale = 3600.0;
    else if (u == "days" || u == "day")
        *scale = 86400.0;
    else
        return false;
    *epoch = utcSeconds(y, mo, d, n >= 4 ? h : 0, n >= 5 ? mi : 0, n >= 6 ? static_cast<int>(s) : 0);
    return true;
}

} // namespace

WeatherData readNetcdf(const std::string& path, const std::optional<GeoSite>& site)
{
    WeatherData d;
    d.file = path;
    d.format = "netCDF";
    if (!site)
        throw InputError(path, 0, "", "a gridded file needs the launch site's latitude and longitude (--site LAT,LON)");
    d.site = *site;
    Nc nc;
    if (int e = nc_open(path.c_str(), NC_NOWRITE, &nc.id); e != NC_NOERR) {
        nc.id = -1;
        throw InputError(path, 0, "", std::string("cannot read as netCDF: ") + nc_strerror(e));
    }
    auto findVar = [&](std::initializer_list<const char*> names, std::string* found) {
        for (const char* n : names) {
            int v = -1;
            if (nc_inq_varid(nc.id, n, &v) == NC_NOERR) {
                if (found)
                    *found = n;
                return v;
            }
        }
        return -1;
    };
    auto findDim = [&](std::initializer_list<const char*> names) {
        for (const char* n : names) {
            int dim = -1;
            if (nc_inq_dimid(nc.id, n, &dim) == NC_NOERR)
                return dim;
        }
        return -1;
    };
    auto readAxis = [&](int var, const char* what) {
        int nd = 0;
        nc_inq_varndims(nc.id, var, &nd);
        int dims[NC_MAX_VAR_DIMS];
        nc_inq_vardimid(nc.id, var, dims);
        std::size_t n = 1;
        for (int k = 0; k < nd; ++k) {
            std::size_t len = 0;
            nc_inq_dimlen(nc.id, dims[k], &len);
            n *= len;
        }
        std::vector<double> a(n);
        if (n && nc_get_var_double(nc.id, var, a.data()) != NC_NOERR)
            throw InputError(path, 0, what, "cannot read the coordinate variable");
        return a;
    };

    std::string latName, lonName, levName, timeName;
    const int vLat = findVar({"latitude", "lat"}, &latName);
    const int vLon = findVar({"longitude", "lon"}, &lonName);
    const int vLev = findVar({"pressure_level", "level", "isobaricInhPa", "plev"}, &levName);
    const int vTime = findVar({"valid_time", "time"}, &timeName);
    if (vLat < 0 || vLon < 0)
        throw InputError(path, 0, "", "no latitude / longitude coordinate variable");
    if (vLev < 0)
        throw InputError(path, 0, "", "no pressure-level coordinate (pressure_level or level)");
    const std::vector<double> lat = readAxis(vLat, latName.c_str());
    const std::vector<double> lon = readAxis(vLon, lonName.c_str());
    std::vector<double> lev = readAxis(vLev, levName.c_str());
    const std::string levUnits = attrText(nc.id, vLev, "units");
    for (double& p : lev)
        p *= levUnits == "Pa" ? 1.0 : 100.0; // hPa / millibars otherwise
    std::vector<std::int64_t> times{0};
    if (vTime >= 0) {
        const std::vector<double> raw = readAxis(vTime, timeName.c_str());
        double scale = 1.0;
        std::int64_t epoch = 0;
        const std::string units = attrText(nc.id, vTime, "units");
        if (!parseTimeUnits(units, &scale, &epoch))
            throw InputError(
                path, 0, timeName, "time units '" + units + "' not understood (expected 'UNIT since DATE')");
        times.clear();
        for (double t : raw)
            times.push_back(epoch + static_cast<std::int64_t>(std::llround(t * scale)));
    }
    const int dTime = vTime >= 0 ? findDim({timeName.c_str()}) : -1;
    const int dLev = findDim({levName.c_str()});
    const int dLat = findDim({latName.c_str()});
    const int dLon = findDim({lonName.c_str()});
    const int dMem = findDim({"number", "realization", "member"});
    std::vector<int> members{0};
    if (dMem >= 0) {
        std::size_t n = 0;
        nc_inq_dimlen(nc.id, dMem, &n);
        members.assign(n, 0);
        char name[NC_MAX_NAME + 1];
        nc_inq_dimname(nc.id, dMem, name);
        const int vMem = findVar({name}, nullptr);
        std::vector<double> m = vMem >= 0 ? readAxis(vMem, name) : std::vector<double>();
        for (std::size_t k = 0; k < n; ++k)
            members[k] = k < m.size() ? static_cast<int>(std::lround(m[k])) : static_cast<int>(k);
    }
    const Stencil st = gridStencil(lat, lon, *site, path);

    const std::size_t nt = times.size(), nl = lev.size(), nm = members.size();
    // field[name][(t * nm + m) * nl + l]
    auto readField = [&](const char* name, bool required) -> std::vector<double> {
        int var = -1;
        if (nc_inq_varid(nc.id, name, &var) != NC_NOERR) {
            if (required)
                throw InputError(path, 0, "", std::string("has no variable '") + name + "'");
            return {};
        }
        int nd = 0;
        nc_inq_varndims(nc.id, var, &nd);
        int dims[NC_MAX_VAR_DIMS];
        nc_inq_vardimid(nc.id, var, dims);
        std::vector<Role> role(static_cast<std::size_t>(nd), RNone);
        std::vector<std::size_t> len(static_cast<std::size_t>(nd), 1);
        for (int k = 0; k < nd; ++k) {
            nc_inq_dimlen(nc.id, dims[k], &len[static_cast<std::size_t>(k)]);
            Role& r = role[static_cast<std::size_t>(k)];
            r = dims[k] == dTime  ? RTime
                : dims[k] == dLev ? RLevel
                : dims[k] == dLat ? RLat
                : dims[k] == dLon ? RLon
                : dims[k] == dMem ? RMember
                                  : RNone;
            if (r == RNone && len[static_cast<std::size_t>(k)] != 1) {
                char dn[NC_MAX_NAME + 1];
                nc_inq_dimname(nc.id, dims[k], dn);
                throw InputError(path, 0, name, std::string("unexpected dimension '") + dn + "'");
            }
        }
        double scale = 1.0, offset = 0.0, fill = kNaN, miss = kNaN;
        attrDouble(nc.id, var, "scale_factor", &scale);
        attrDouble(nc.id, var, "add_offset", &offset);
        attrDouble(nc.id, var, "_FillValue", &fill);
        attrDouble(nc.id, var, "missing_value", &miss);
        std::vector<double> out(nt * nm * nl, 0.0);
        std::vector<double> buf;
        for (int c = 0; c < 4; ++c) {
            if (st.w[c] == 0.0)
                continue;
            std::vector<std::size_t> start(static_cast<std::size_t>(nd), 0), count(static_cast<std::size_t>(nd), 1);
            std::size_t total = 1;
            for (std::size_t k = 0; k < role.size(); ++k) {
                if (role[k] == RLat)
                    start[k] = st.ilat[c];
                else if (role[k] == RLon)
                    start[k] = st.ilon[c];
                else
                    count[k] = len[k];
                total *= count[k];
            }
            buf.resize(total);
            if (int e = nc_get_vara_double(nc.id, var, start.data(), count.data(), buf.data()); e != NC_NOERR)
                throw InputError(path, 0, name, std::string("cannot read: ") + nc_strerror(e));
            // Walk the hyperslab in its own order, placing values by role.
            std::vector<std::size_t> pos(role.size(), 0);
            for (std::size_t n = 0; n < total; ++n) {
                std::size_t t = 0, l = 0, m = 0;
                for (std::size_t k = 0; k < role.size(); ++k) {
                    if (role[k] == RTime)
                        t = pos[k];
                    else if (role[k] == RLevel)
                        l = pos[k];
                    else if (role[k] == RMember)
                        m = pos[k];
                }
                const double raw = buf[n];
                const bool bad = raw == fill || raw == miss || !std::isfinite(raw);
                double& o = out[(t * nm + m) * nl + l];
                o += bad ? kNaN : st.w[c] * (raw * scale + offset);
                for (std::size_t k = role.size(); k-- > 0;) {
                    if (++pos[k] < count[k])
                        break;
                    pos[k] = 0;
                }
            }
        }
        return out;
    };
    std::vector<double> z = readField("z", false);
    const bool gh = z.empty();
    if (gh)
        z = readField("gh", false);
    if (z.empty())
        throw InputError(path, 0, "", "has no geopotential ('z', m^2/s^2) or geopotential height ('gh')");
    const std::vector<double> t = readField("t", true), u = readField("u", true), v = readField("v", true);
    const std::vector<double> r = readField("r", false), q = readField("q", false);

    ProfileSet set;
    for (std::size_t ti = 0; ti < nt; ++ti)
        for (std::size_t mi = 0; mi < nm; ++mi) {
            Column c;
            for (std::size_t l = 0; l < nl; ++l) {
                const std::size_t k = (ti * nm + mi) * nl + l;
                c.pressure.push_back(lev[l]);
                c.height.push_back(gh ? z[k] : z[k] / 9.80665);
                c.temperature.push_back(t[k]);
                c.u.push_back(u[k]);
                c.v.push_back(v[k]);
                if (!r.empty())
                    c.relativeHumidity.push_back(r[k]);
                if (!q.empty())
                    c.specificHumidity.push_back(q[k]);
            }
            const std::string where = formatUtcTime(times[ti]) + " member " + std::to_string(members[mi]);
            set.entries.push_back({times[ti], members[mi], buildProfile(c, path, where)});
        }
    set.finish(d);
    return d;
}

} // namespace simcore::weather
