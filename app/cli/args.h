#pragma once
// A tiny option parser shared by the sub-commands: "--name value" and
// "--flag" options, the rest positional. Unknown options are errors.
#include <map>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace cli {

class UsageError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

struct ParsedArgs {
    std::vector<std::string> positional;
    std::map<std::string, std::string> values;
    std::set<std::string> flags;

    bool has(const std::string& name) const { return values.count(name) || flags.count(name); }
    std::optional<std::string> get(const std::string& name) const;
    std::string get(const std::string& name, const std::string& def) const;
    /// Integer option; throws UsageError naming the option on a bad value.
    long getInt(const std::string& name, long def) const;
    double getDouble(const std::string& name, double def) const;
};

/// Ground polygons given on the command line: "E,N;E,N;E,N" (metres from
/// the launch site), several separated by '|'. Throws UsageError naming
/// `option` for a malformed list or a polygon of fewer than 3 vertices.
std::vector<std::vector<std::pair<double, double>>> parsePolygons(const std::string& option, const std::string& value);

/// valueOptions take a value ("--runs 10" or "--runs=10"); flagOptions do not.
ParsedArgs parseArgs(const std::vector<std::string>& args, const std::set<std::string>& valueOptions,
    const std::set<std::string>& flagOptions = {});

} // namespace cli
