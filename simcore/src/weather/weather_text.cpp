// Text weather files: the University of Wyoming's TEXT:LIST sounding page,
// IGRA2 sounding records and Open-Meteo's forecast JSON (nlohmann-json).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <regex>

#include <nlohmann/json.hpp>

#include "weather_internal.h"

namespace simcore::weather {

namespace {

constexpr double kKnot = 1852.0 / 3600.0; // m/s

std::string lowerCase(std::string s)
{
    for (char& c : s)
        c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return s;
}

/// A number in s[b, e), NaN if blank or not a number.
double field(const std::string& s, std::size_t b, std::size_t e)
{
    if (b >= s.size())
        return kNaN;
    std::string f = s.substr(b, std::min(e, s.size()) - b);
    const auto nb = f.find_first_not_of(" \t\r");
    if (nb == std::string::npos)
        return kNaN;
    f = f.substr(nb);
    char* end = nullptr;
    const double v = std::strtod(f.c_str(), &end);
    if (end == f.c_str())
        return kNaN;
    for (; *end; ++end)
        if (!std::isspace(static_cast<unsigned char>(*end)))
            return kNaN;
    return v;
}

std::vector<std::string> splitLines(const std::string& text)
{
    std::vector<std::string> lines;
    std::size_t pos = 0;
    while (pos <= text.size()) {
        std::size_t nl = text.find('\n', pos);
        if (nl == std::string::npos)
            nl = text.size();
        std::string l = text.substr(pos, nl - pos);
        if (!l.empty() && l.back() == '\r')
            l.pop_back();
        lines.push_back(std::move(l));
        pos = nl + 1;
    }
    return lines;
}

/// Relative humidity (%) from the temperature and the dew point (K).
double rhFromDewPoint(double t, double td)
{
    auto es = [](double k) {
        const double c = k - 273.15;
        return 611.2 * std::exp(17.67 * c / (c + 243.5));
    };
    return 100.0 * es(td) / es(t);
}

} // namespace

// ------------------------------------------------------------------ Wyoming

WeatherData parseWyoming(const std::string& text, const std::string& path)
{
    WeatherData d;
    d.file = path;
    d.format = "Wyoming sounding";
    d.station = true;
    const std::string low = lowerCase(text);
    const std::size_t pre = low.find("<pre>");
    const std::size_t preEnd = low.find("</pre>", pre);
    if (pre == std::string::npos || preEnd == std::string::npos)
        throw InputError(path, 0, "", "no <PRE> table (save the TEXT:LIST page of the sounding)");
    // Line numbers in messages count from the file's start.
    const int firstLine = static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(pre), '\n')) + 1;
    const std::vector<std::string> lines = splitLines(text.substr(pre + 5, preEnd - pre - 5));
    int header = -1;
    for (std::size_t i = 0; i < lines.size(); ++i)
        if (lines[i].find("PRES") != std::string::npos && lines[i].find("HGHT") != std::string::npos) {
            header = static_cast<int>(i);
            break;
        }
    if (header < 0)
        throw InputError(path, firstLine, "", "the table has no header line with PRES and HGHT");
    // Columns are right-aligned under their names: a field ends where its name ends.
    const std::string& h = lines[static_cast<std::size_t>(header)];
    std::map<std::string, std::pair<std::size_t, std::size_t>> cols;
    {
        std::size_t prevEnd = 0, i = 0;
        while (i < h.size()) {
            while (i < h.size() && h[i] == ' ')
                ++i;
            const std::size_t b = i;
            while (i < h.size() && h[i] != ' ')
                ++i;
            if (i > b) {
                cols[h.substr(b, i - b)] = {prevEnd, i};
                prevEnd = i;
            }
        }
    }
    for (const char* need : {"PRES", "HGHT", "TEMP"})
        if (!cols.count(need))
            throw InputError(path, firstLine + header, need, "column missing from the table's header");
    const bool knots = cols.count("SKNT") > 0;
    if (!cols.count("DRCT") || (!knots && !cols.count("SPED")))
        throw InputError(path, firstLine + header, "DRCT", "the table needs DRCT and SKNT (or SPED) columns");
    auto get = [&](const std::string& line, const char* name) {
        const auto it = cols.find(name);
        return it == cols.end() ? kNaN : field(line, it->second.first, it->second.second);
    };
    Column c;
    for (std::size_t i = static_cast<std::size_t>(header) + 1; i < lines.size(); ++i) {
        const std::string& l = lines[i];
        if (l.find_first_not_of(" -") == std::string::npos ||
            l.find_first_of("abcdefghijklmnopqrstuvwxyz%/") != std::string::npos)
            continue; // rules, the units line, blank lines
        const double p = get(l, "PRES");
        if (!std::isfinite(p))
            throw InputError(path, firstLine + static_cast<int>(i), "PRES", "not a number: '" + l + "'");
        c.pressure.push_back(p * 100.0);
        c.height.push_back(get(l, "HGHT")); // geopotential metres
        c.temperature.push_back(get(l, "TEMP") + 273.15);
        c.mixingRatio.push_back(get(l, "MIXR") / 1000.0);
        c.relativeHumidity.push_back(get(l, "RELH"));
        c.directionFrom.push_back(get(l, "DRCT"));
        c.speed.push_back(knots ? get(l, "SKNT") * kKnot : get(l, "SPED"));
    }
    // Station information after the table.
    auto info = [&](const char* key) -> std::string {
        const std::size_t k = text.find(key, preEnd);
        if (k == std::string::npos)
            return {};
        const std::size_t b = text.find(':', k);
        const std::size_t e = text.find('\n', b);
        std::string v = text.substr(b + 1, e == std::string::npos ? std::string::npos : e - b - 1);
        v.erase(0, v.find_first_not_of(' '));
        while (!v.empty() && (v.back() == ' ' || v.back() == '\r'))
            v.pop_back();
        return v;
    };
    const std::string la = info("Station latitude"), lo = info("Station longitude"), ot = info("Observation time");
    if (la.empty() || lo.empty())
        throw InputError(path, 0, "", "no 'Station latitude' / 'Station longitude' in the station information");
    d.site.latitudeDeg = std::atof(la.c_str());
    d.site.longitudeDeg = std::atof(lo.c_str());
    int yy = 0, mo = 0, dd = 0, hh = 0, mi = 0;
    if (std::sscanf(ot.c_str(), "%2d%2d%2d/%2d%2d", &yy, &mo, &dd, &hh, &mi) != 5)
        throw InputError(path, 0, "", "no 'Observation time: YYMMDD/HHMM' in the station information");
    const std::int64_t t = utcSeconds(yy < 70 ? 2000 + yy : 1900 + yy, mo, dd, hh, mi);
    ProfileSet set;
    set.entries.push_back({t, 0, buildProfile(c, path, "sounding " + formatUtcTime(t))});
    set.finish(d);
    return d;
}

// -------------------------------------------------------------------- IGRA2

WeatherData parseIgra2(const std::string& text, const std::string& path)
{
    WeatherData d;
    d.file = path;
    d.format = "IGRA2";
    d.station = true;
    const std::vector<std::string> lines = splitLines(text);
    ProfileSet set;
    bool haveSite = false;
    // IGRA2 data format (igra2-data-format.txt): fixed columns, 1-based
    // positions; -9999 missing, -8888 removed by quality control.
    auto num = [](const std::string& l, int b, int e) {
        const double v = field(l, static_cast<std::size_t>(b - 1), static_cast<std::size_t>(e));
        return (v == -9999.0 || v == -8888.0) ? kNaN : v;
    };
    std::size_t i = 0;
    while (i < lines.size()) {
        const std::string& hl = lines[i];
        if (hl.empty() || hl.find_first_not_of(' ') == std::string::npos) {
            ++i;
            continue;
        }
        const int lineNo = static_cast<int>(i) + 1;
        if (hl[0] != '#' || hl.size() < 71)
            throw InputError(path, lineNo, "", "expected an IGRA2 header record ('#' + station, date, 71 columns)");
        const double year = num(hl, 14, 17), month = num(hl, 19, 20), day = num(hl, 22, 23);
        double hour = num(hl, 25, 26);
        double minute = 0.0;
        if (hour == 99.0 || !std::isfinite(hour)) {
            const double rel = num(hl, 28, 31); // release time HHMM, 9999 = missing
            if (!std::isfinite(rel) || rel == 9999.0)
                throw InputError(path, lineNo, "HOUR", "neither the nominal hour nor the release time is given");
            hour = std::floor(rel / 100.0);
            minute = std::fmod(rel, 100.0) == 99.0 ? 0.0 : std::fmod(rel, 100.0);
        }
        const double numLev = num(hl, 33, 36), latv = num(hl, 56, 62), lonv = num(hl, 64, 71);
        if (!std::isfinite(year + month + day) || !std::isfinite(numLev))
            throw InputError(path, lineNo, "", "the header's date or level count is not a number");
        if (!haveSite && std::isfinite(latv) && std::isfinite(lonv)) {
            d.site.latitudeDeg = latv / 10000.0;
            d.site.longitudeDeg = lonv / 10000.0;
            haveSite = true;
        }
        const std::int64_t t = utcSeconds(static_cast<int>(year), static_cast<int>(month), static_cast<int>(day),
            static_cast<int>(hour), static_cast<int>(minute));
        Column c;
        const std::size_t n = static_cast<std::size_t>(numLev);
        if (i + n >= lines.size())
            throw InputError(
                path, lineNo, "NUMLEV", "the header announces " + std::to_string(n) + " levels, the file ends before");
        for (std::size_t k = 1; k <= n; ++k) {
            const std::string& l = lines[i + k];
            if (l.empty() || l[0] == '#')
                throw InputError(path, lineNo + static_cast<int>(k), "NUMLEV",
                    "the header announces " + std::to_string(n) + " levels, found " + std::to_string(k - 1));
            const double p = num(l, 10, 15), z = num(l, 17, 21), tc = num(l, 23, 27), rh = num(l, 29, 33),
                         dp = num(l, 35, 39), wd = num(l, 41, 45), ws = num(l, 47, 51);
            c.pressure.push_back(p);
            c.height.push_back(z);
            c.temperature.push_back(tc / 10.0 + 273.15);
            const double tk = tc / 10.0 + 273.15;
            c.relativeHumidity.push_back(std::isfinite(rh) ? rh / 10.0 : rhFromDewPoint(tk, tk - dp / 10.0));
            c.directionFrom.push_back(wd);
            c.speed.push_back(ws / 10.0);
        }
        try {
            set.entries.push_back({t, 0, buildProfile(c, path, "sounding " + formatUtcTime(t))});
        } catch (const InputError& e) {
            d.warnings.push_back(e.message() + " (skipped)");
        }
        i += n + 1;
    }
    if (!haveSite)
        throw InputError(path, 0, "", "no station latitude / longitude in the header records");
    set.finish(d);
    return d;
}

// --------------------------------------------------------------- Open-Meteo

WeatherData parseOpenMeteo(const std::string& text, const std::string& path)
{
    WeatherData d;
    d.file = path;
    d.format = "Open-Meteo";
    d.station = true;
    nlohmann::json j;
    try {
        j = nlohmann::json::parse(text);
    } catch (const nlohmann::json::parse_error& e) {
        // e.byte is the offset of the error: give its line.
        const std::size_t at = std::min<std::size_t>(e.byte, text.size());
        const int line = static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(at), '\n')) + 1;
        throw InputError(path, line, "", std::string("not valid JSON: ") + e.what());
    }
    if (j.is_array())
        throw InputError(path, 0, "", "holds several locations; ask Open-Meteo for one latitude and longitude");
    if (!j.is_object() || !j.contains("hourly") || !j["hourly"].is_object())
        throw InputError(path, 0, "hourly", "no 'hourly' object (ask for the pressure-level variables hourly)");
    if (!j.contains("latitude") || !j["latitude"].is_number() || !j.contains("longitude") ||
        !j["longitude"].is_number())
        throw InputError(path, 0, "", "no 'latitude' / 'longitude'");
    d.site.latitudeDeg = j["latitude"].get<double>();
    d.site.longitudeDeg = j["longitude"].get<double>();
    const long offset = j.contains("utc_offset_seconds") && j["utc_offset_seconds"].is_number()
        ? j["utc_offset_seconds"].get<long>()
        : 0;
    const nlohmann::json& hourly = j["hourly"];
    const nlohmann::json units = j.contains("hourly_units") ? j["hourly_units"] : nlohmann::json::object();
    if (!hourly.contains("time") || !hourly["time"].is_array())
        throw InputError(path, 0, "time", "no 'time' list in 'hourly'");
    std::vector<std::int64_t> times;
    for (const auto& t : hourly["time"]) {
        if (t.is_number_integer())
            times.push_back(t.get<std::int64_t>()); // timeformat=unixtime
        else if (t.is_string()) {
            const auto v = parseUtcTime(t.get<std::string>());
            if (!v)
                throw InputError(path, 0, "time", "not a time: '" + t.get<std::string>() + "'");
            times.push_back(*v - offset); // local time of the timezone asked for
        } else
            throw InputError(path, 0, "time", "a time is neither a string nor a number");
    }
    // variable_<level>hPa[_memberNN]
    static const std::regex re(
        R"(^(temperature|wind_speed|windspeed|wind_direction|winddirection|geopotential_height|relative_humidity|relativehumidity)_([0-9.]+)hPa(?:_member([0-9]+))?$)");
    struct Series {
        const nlohmann::json* values;
        double scale = 1.0, offset = 0.0;
    };
    // member -> level (hPa) -> variable -> series
    std::map<int, std::map<double, std::map<std::string, Series>>> vars;
    for (auto it = hourly.begin(); it != hourly.end(); ++it) {
        std::smatch m;
        const std::string key = it.key();
        if (!std::regex_match(key, m, re))
            continue;
        if (!it.value().is_array() || it.value().size() != times.size())
            throw InputError(path, 0, key, "not a list as long as 'time'");
        std::string var = m[1].str();
        if (var == "windspeed")
            var = "wind_speed";
        if (var == "winddirection")
            var = "wind_direction";
        if (var == "relativehumidity")
            var = "relative_humidity";
        Series s{&it.value()};
        const std::string u = units.contains(key) && units[key].is_string() ? units[key].get<std::string>() : "";
        if (var == "temperature") {
            if (u.empty() || u == "°C")
                s.offset = 273.15;
            else if (u == "°F")
                s.scale = 5.0 / 9.0, s.offset = 273.15 - 32.0 * 5.0 / 9.0;
            else if (u != "K")
                throw InputError(path, 0, key, "unknown temperature unit '" + u + "'");
        } else if (var == "wind_speed") {
            if (u.empty() || u == "km/h")
                s.scale = 1.0 / 3.6;
            else if (u == "mp/h" || u == "mph")
                s.scale = 0.44704;
            else if (u == "kn" || u == "kt")
                s.scale = kKnot;
            else if (u != "m/s")
                throw InputError(path, 0, key, "unknown wind speed unit '" + u + "'");
        }
        const int member = m[3].matched ? std::atoi(m[3].str().c_str()) : 0;
        vars[member][std::atof(m[2].str().c_str())][var] = s;
    }
    if (vars.empty())
        throw InputError(path, 0, "hourly",
            "no pressure-level variables (temperature_850hPa, wind_speed_850hPa, wind_direction_850hPa, "
            "geopotential_height_850hPa, ...)");
    ProfileSet set;
    for (const auto& [member, levels] : vars) {
        for (const char* need : {"temperature", "wind_speed", "wind_direction", "geopotential_height"}) {
            bool any = false;
            for (const auto& [lev, vs] : levels)
                any = any || vs.count(need);
            if (!any)
                throw InputError(path, 0, "hourly",
                    std::string("no ") + need + "_<level>hPa variable" +
                        (member ? " for member " + std::to_string(member) : std::string()));
        }
        for (std::size_t ti = 0; ti < times.size(); ++ti) {
            Column c;
            auto val = [&](const std::map<std::string, Series>& vs, const char* name) {
                const auto it = vs.find(name);
                if (it == vs.end())
                    return kNaN;
                const nlohmann::json& x = (*it->second.values)[ti];
                return x.is_number() ? x.get<double>() * it->second.scale + it->second.offset : kNaN;
            };
            for (const auto& [lev, vs] : levels) {
                c.pressure.push_back(lev * 100.0);
                c.height.push_back(val(vs, "geopotential_height"));
                c.temperature.push_back(val(vs, "temperature"));
                c.speed.push_back(val(vs, "wind_speed"));
                c.directionFrom.push_back(val(vs, "wind_direction"));
                c.relativeHumidity.push_back(val(vs, "relative_humidity"));
            }
            const std::string where = formatUtcTime(times[ti]) + " member " + std::to_string(member);
            set.entries.push_back({times[ti], member, buildProfile(c, path, where)});
        }
    }
    set.finish(d);
    return d;
}

} // namespace simcore::weather
