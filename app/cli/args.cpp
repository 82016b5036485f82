#include "args.h"

#include <cerrno>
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
