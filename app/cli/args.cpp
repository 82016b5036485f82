#include "args.h"

#include <algorithm>

#include <cerrno>
#include <cmath>
#include <cstdlib>

namespace cli {

std::optional<std::string> ParsedArgs::get(const std::string& name) const
{
    auto it = values.find(name);
    if (it == values.end())
        return std::nullopt;
    return it->second;
}

std::string ParsedArgs::get(const std::string& name, const std::string& def) const
{
    auto v = get(name);
    return v ? *v : def;
}

long ParsedArgs::getInt(const std::string& name, long def) const
{
    auto v = get(name);
    if (!v)
        return def;
    char* end = nullptr;
    errno = 0;
    long r = std::strtol(v->c_str(), &end, 10);
    if (v->empty() || *end != '\0' || errno == ERANGE)
        throw UsageError("--" + name + ": expected an integer, got '" + *v + "'");
    return r;
}

double ParsedArgs::getDouble(const std::string& name, double def) const
{
    auto v = get(name);
    if (!v)
        return def;
    char* end = nullptr;
    double r = std::strtod(v->c_str(), &end);
    if (v->empty() || *end != '\0')
        throw UsageError("--" + name + ": expected a number, got '" + *v + "'");
    return r;
}

std::vector<std::vector<std::pair<double, double>>> parsePolygons(const std::string& option, const std::string& value)
{
    std::vector<std::vector<std::pair<double, double>>> polygons(1);
    std::size_t pos = 0;
    while (pos <= value.size()) {
        const std::size_t end = std::min(value.find_first_of(";|", pos), value.size());
        const std::string pair = value.substr(pos, end - pos);
        const auto comma = pair.find(',');
        if (comma == std::string::npos)
            throw UsageError(
                "--" + option + ": expected E,N;E,N;E,N (several polygons separated by '|'), got '" + value + "'");
        char* e1 = nullptr;
        char* e2 = nullptr;
        const double e = std::strtod(pair.c_str(), &e1);
        const double n = std::strtod(pair.c_str() + comma + 1, &e2);
        if (e1 != pair.c_str() + comma || *e2 != '\0' || comma + 1 == pair.size() || !std::isfinite(e) ||
            !std::isfinite(n))
            throw UsageError("--" + option + ": '" + pair + "' is not E,N in metres");
        polygons.back().emplace_back(e, n);
        if (end < value.size() && value[end] == '|')
            polygons.emplace_back();
        pos = end + 1;
    }
    for (const auto& p : polygons)
        if (p.size() < 3)
            throw UsageError("--" + option + ": a polygon needs at least 3 vertices");
    return polygons;
}

ParsedArgs parseArgs(const std::vector<std::string>& args, const std::set<std::string>& valueOptions,
    const std::set<std::string>& flagOptions)
{
    ParsedArgs p;
    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::string& a = args[i];
        if (a.size() > 2 && a.compare(0, 2, "--") == 0) {
            std::string name = a.substr(2), value;
            bool inlineValue = false;
            if (auto eq = name.find('='); eq != std::string::npos) {
                value = name.substr(eq + 1);
                name = name.substr(0, eq);
                inlineValue = true;
            }
            if (valueOptions.count(name)) {
                if (!inlineValue) {
                    if (i + 1 >= args.size())
                        throw UsageError("--" + name + " needs a value");
                    value = args[++i];
                }
                p.values[name] = value;
            } else if (flagOptions.count(name) && !inlineValue) {
                p.flags.insert(name);
            } else {
                throw UsageError("unknown option --" + name);
            }
        } else {
            p.positional.push_back(a);
        }
    }
    return p;
}

} // namespace cli
