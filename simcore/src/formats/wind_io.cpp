// Wind profile files: the original's WindProfile XML and a CSV form.
#include "simcore/formats/wind_io.h"

#include <cmath>

#include "crs_xml_util.h"
#include "simcore/core/atomic_file.h"
#include "simcore/core/sniff.h"

namespace simcore {

using tinyxml2::XMLElement;
using namespace crsxml;

namespace {

constexpr double kPi = 3.14159265358979323846;

std::string trimmed(std::string_view s)
{
    std::size_t b = 0, e = s.size();
    while (b < e && (s[b] == ' ' || s[b] == '\t' || s[b] == '\r' || s[b] == '\n'))
        ++b;
    while (e > b && (s[e - 1] == ' ' || s[e - 1] == '\t' || s[e - 1] == '\r' || s[e - 1] == '\n'))
        --e;
    return std::string(s.substr(b, e - b));
}

std::vector<std::string> splitCommas(std::string_view line)
{
    std::vector<std::string> r;
    std::size_t start = 0;
    while (true) {
        std::size_t c = line.find(',', start);
        if (c == std::string_view::npos) {
            r.push_back(trimmed(line.substr(start)));
            break;
        }
        r.push_back(trimmed(line.substr(start, c - start)));
        start = c + 1;
    }
    return r;
}

std::string lower(std::string s)
{
    for (char& c : s)
        c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return s;
}

} // namespace

std::vector<std::string> validateWindProfile(const WindProfile& w)
{
    std::vector<std::string> p;
    const std::size_t n = w.altitude.size();
    if (n == 0)
        p.push_back("no altitudes");
    if (w.east.size() != n || w.north.size() != n || w.up.size() != n)
        p.push_back("east/north/up lists differ in length from the altitude list");
    if (!w.density.empty() && w.density.size() != n)
        p.push_back("density list differs in length from the altitude list");
    if (!w.temperature.empty() && w.temperature.size() != n)
        p.push_back("temperature list differs in length from the altitude list");
    for (std::size_t i = 1; i < n; ++i)
        if (!(w.altitude[i] > w.altitude[i - 1])) {
            p.push_back("altitudes do not increase strictly at level " + std::to_string(i + 1));
            break;
        }
    auto finite = [&](const std::vector<double>& v, const char* what, bool positive) {
        for (std::size_t i = 0; i < v.size(); ++i)
            if (!std::isfinite(v[i]) || (positive && !(v[i] > 0.0))) {
                p.push_back(std::string(what) + " at level " + std::to_string(i + 1) + " is " +
                    (positive ? "not a positive number" : "not finite"));
                return;
            }
    };
    finite(w.altitude, "altitude", false);
    finite(w.east, "east component", false);
    finite(w.north, "north component", false);
    finite(w.up, "up component", false);
    finite(w.density, "density", true);
    finite(w.temperature, "temperature", true);
    return p;
}

WindProfile parseWindProfileXml(const std::string& xmlText, const std::string& file)
{
    tinyxml2::XMLDocument doc;
    parse(doc, xmlText, file);
    const XMLElement* r = root(doc, "WindProfile", file);
    WindProfile w;
    if (const XMLElement* n = optionalChild(r, "Name"))
        w.name = trimmed(text(n));
    const XMLElement* altEl = child(r, "Altitude", file);
    w.altitude = list(altEl, file);
    if (w.altitude.empty())
        fail(altEl, file, "empty list (at least one altitude is needed)");
    requireIncreasing(w.altitude, altEl, file);
    struct F {
        const char* name;
        std::vector<double>* v;
        bool optional;
    };
    F fields[] = {{"XWind", &w.east, false}, {"YWind", &w.north, false}, {"ZWind", &w.up, false},
        {"Rho", &w.density, true}, {"Theta", &w.temperature, true}};
    for (const F& f : fields) {
        const XMLElement* e = f.optional ? optionalChild(r, f.name) : child(r, f.name, file);
        if (!e)
            continue;
        *f.v = list(e, file);
        requireLength(*f.v, w.altitude.size(), e, file, "Altitude");
        if (f.optional)
            requirePositive(*f.v, e, file, false);
    }
    return w;
}

WindProfile readWindProfileXml(const std::string& path) { return parseWindProfileXml(readFile(path), path); }

WindProfile parseWindCsv(const std::string& text, const std::string& file)
{
    enum Col { Alt, East, North, Up, Speed, Dir, Rho, Temp, NCol };
    const char* names[NCol] = {
        "altitude_m", "east_mps", "north_mps", "up_mps", "speed_mps", "direction_deg", "density_kgm3", "temperature_k"};
    int col[NCol];
    for (int& c : col)
        c = -1;
    std::vector<std::string> header;
    int headerLine = 0;
    WindProfile w;
    std::vector<double> speed, dir;
    std::size_t pos = 0;
    int line = 0;
    while (pos <= text.size()) {
        std::size_t nl = text.find('\n', pos);
        if (nl == std::string::npos)
            nl = text.size();
        std::string_view raw(text.data() + pos, nl - pos);
        pos = nl + 1;
        ++line;
        if (line == 1 && raw.size() >= 3 && static_cast<unsigned char>(raw[0]) == 0xEF)
            raw.remove_prefix(3); // UTF-8 byte order mark
        const std::string t = trimmed(raw);
        if (t.empty() || t[0] == '#')
            continue;
        const auto cells = splitCommas(t);
        if (header.empty()) {
            header = cells;
            headerLine = line;
            for (std::size_t i = 0; i < cells.size(); ++i) {
                const std::string h = lower(cells[i]);
                bool known = false;
                for (int c = 0; c < NCol; ++c)
                    if (h == names[c]) {
                        if (col[c] >= 0)
                            throw InputError(file, line, cells[i], "column appears twice in the header");
                        col[c] = static_cast<int>(i);
                        known = true;
                    }
                if (!known)
                    throw InputError(file, line, cells[i],
                        "unknown column (expected altitude_m, east_mps, north_mps, up_mps, "
                        "speed_mps, direction_deg, density_kgm3, temperature_k)");
            }
            if (col[Alt] < 0)
                throw InputError(file, line, "altitude_m", "missing column in the header");
            const bool comp = col[East] >= 0 || col[North] >= 0;
            const bool polar = col[Speed] >= 0 || col[Dir] >= 0;
            if (comp == polar)
                throw InputError(file, line, "",
                    "the header needs either east_mps and north_mps, or speed_mps "
                    "and direction_deg");
            if (comp && (col[East] < 0 || col[North] < 0))
                throw InputError(file, line, col[East] < 0 ? "east_mps" : "north_mps", "missing column in the header");
            if (polar && (col[Speed] < 0 || col[Dir] < 0))
                throw InputError(
                    file, line, col[Speed] < 0 ? "speed_mps" : "direction_deg", "missing column in the header");
            continue;
        }
        if (cells.size() != header.size())
            throw InputError(file, line, "",
                "row has " + std::to_string(cells.size()) + " cells, the header has " + std::to_string(header.size()));
        auto get = [&](int c) -> double {
            double v = 0.0;
            if (!parseDouble(cells[static_cast<std::size_t>(col[c])], &v))
                throw InputError(file, line, header[static_cast<std::size_t>(col[c])],
                    "not a finite number: '" + cells[static_cast<std::size_t>(col[c])] + "'");
            return v;
        };
        const double alt = get(Alt);
        if (!w.altitude.empty() && !(alt > w.altitude.back()))
            throw InputError(file, line, header[static_cast<std::size_t>(col[Alt])],
                "altitudes must increase strictly from row to row");
        w.altitude.push_back(alt);
        if (col[East] >= 0) {
            w.east.push_back(get(East));
            w.north.push_back(get(North));
        } else {
            const double s = get(Speed), d = get(Dir);
            if (s < 0.0)
                throw InputError(
                    file, line, header[static_cast<std::size_t>(col[Speed])], "speed must not be negative");
            // Direction the wind comes FROM, clockwise from north; the
            // profile's vector points there too.
            w.east.push_back(s * std::sin(d * kPi / 180.0));
            w.north.push_back(s * std::cos(d * kPi / 180.0));
        }
        w.up.push_back(col[Up] >= 0 ? get(Up) : 0.0);
        if (col[Rho] >= 0) {
            const double v = get(Rho);
            if (!(v > 0.0))
                throw InputError(file, line, header[static_cast<std::size_t>(col[Rho])], "density must be positive");
            w.density.push_back(v);
        }
        if (col[Temp] >= 0) {
            const double v = get(Temp);
            if (!(v > 0.0))
                throw InputError(
                    file, line, header[static_cast<std::size_t>(col[Temp])], "temperature must be positive (K)");
            w.temperature.push_back(v);
        }
    }
    if (header.empty())
        throw InputError(file, 0, "", "empty wind file (no header line)");
    if (w.altitude.empty())
        throw InputError(file, headerLine, "", "no data rows after the header");
    return w;
}

WindProfile readWindCsv(const std::string& path)
{
    WindProfile w = parseWindCsv(readFile(path), path);
    if (w.name.empty()) {
        std::string n = path.substr(path.find_last_of('/') + 1);
        w.name = n.substr(0, n.find_last_of('.'));
    }
    return w;
}

WindProfile readWindProfile(const std::string& path)
{
    const std::string text = readFile(path);
    if (looksLikeXml(text))
        return parseWindProfileXml(text, path);
    WindProfile w = parseWindCsv(text, path);
    std::string n = path.substr(path.find_last_of('/') + 1);
    w.name = n.substr(0, n.find_last_of('.'));
    return w;
}

std::string formatWindCsv(const WindProfile& w)
{
    const bool rho = w.density.size() == w.altitude.size() && !w.density.empty();
    const bool temp = w.temperature.size() == w.altitude.size() && !w.temperature.empty();
    std::string s = "# wind profile";
    if (!w.name.empty())
        s += " " + w.name;
    s += ": components of the vector the wind blows FROM (as XWind/YWind/ZWind of the original)\n";
    s += "altitude_m,east_mps,north_mps,up_mps";
    if (rho)
        s += ",density_kgm3";
    if (temp)
        s += ",temperature_k";
    s += '\n';
    for (std::size_t i = 0; i < w.altitude.size(); ++i) {
        s += formatNumber(w.altitude[i]) + ',' + formatNumber(i < w.east.size() ? w.east[i] : 0.0) + ',' +
            formatNumber(i < w.north.size() ? w.north[i] : 0.0) + ',' + formatNumber(i < w.up.size() ? w.up[i] : 0.0);
        if (rho)
            s += ',' + formatNumber(w.density[i]);
        if (temp)
            s += ',' + formatNumber(w.temperature[i]);
        s += '\n';
    }
    return s;
}

void writeWindCsv(const std::string& path, const WindProfile& w) { writeFileAtomic(path, formatWindCsv(w)); }

void applyWindProfile(SimulationCase& sc, const WindProfile& w, bool withAtmosphere)
{
    sc.wind = w;
    if (sc.wind.up.size() != sc.wind.altitude.size())
        sc.wind.up.assign(sc.wind.altitude.size(), 0.0);
    if (withAtmosphere && !w.density.empty() && w.density.size() == w.altitude.size() &&
        w.temperature.size() == w.altitude.size()) {
        sc.atmosphere.kind = AtmosphereKind::Table;
        sc.atmosphere.altitude = w.altitude;
        sc.atmosphere.density = w.density;
        sc.atmosphere.temperature = w.temperature;
    }
}

} // namespace simcore
