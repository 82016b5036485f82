#include "shard_plan.h"

#include <cerrno>
#include <cstdlib>

#include "args.h"

namespace cli {

RunSlice sliceOf(long runs, int parts, int index)
{
    if (parts < 1 || index < 0 || index >= parts || runs < 0)
        return {};
    // floor(runs * k / parts) without overflowing runs * k.
    const auto at = [&](long k) {
        const long q = runs / parts, r = runs % parts;
        return q * k + (r * k) / parts;
    };
    return {at(index), at(index + 1)};
}

std::string describeSlice(const RunSlice& s)
{
    if (s.size() <= 0)
        return "no runs";
    if (s.size() == 1)
        return "run " + std::to_string(s.begin);
    return "runs " + std::to_string(s.begin) + ".." + std::to_string(s.end - 1);
}

namespace {

long parseCount(const std::string& s, const std::string& what)
{
    char* end = nullptr;
    errno = 0;
    const long v = std::strtol(s.c_str(), &end, 10);
    if (s.empty() || *end != '\0' || errno == ERANGE)
        throw UsageError("--shard: " + what + " '" + s + "' is not an integer");
    return v;
}

long slurmEnv(const char* name)
{
    const char* v = std::getenv(name);
    if (!v || !*v)
        throw UsageError(std::string("--shard slurm: ") + name + " is not set (not inside a Slurm job array?)");
    return parseCount(v, name);
}

} // namespace

ShardSpec parseShardSpec(const std::string& text)
{
    ShardSpec spec;
    const auto slash = text.find('/');
    const std::string k = text.substr(0, slash);
    const std::string m = slash == std::string::npos ? std::string() : text.substr(slash + 1);
    long index = 0, count = 0;
    if (k == "slurm") {
        const long id = slurmEnv("SLURM_ARRAY_TASK_ID");
        const char* minText = std::getenv("SLURM_ARRAY_TASK_MIN");
        const long min = minText && *minText ? parseCount(minText, "SLURM_ARRAY_TASK_MIN") : 0;
        index = id - min + 1;
        count = m.empty() ? slurmEnv("SLURM_ARRAY_TASK_COUNT") : parseCount(m, "shard count M");
    } else {
        if (slash == std::string::npos)
            throw UsageError("--shard: expected K/M (shard K of M, K from 1), got '" + text + "'");
        index = parseCount(k, "shard number K");
        count = parseCount(m, "shard count M");
    }
    if (count < 1 || count > 1000000)
        throw UsageError("--shard: the shard count M must be between 1 and 1000000, got " + std::to_string(count));
    if (index < 1 || index > count)
        throw UsageError("--shard: the shard number K must be between 1 and M = " + std::to_string(count) +
            " (K counts from 1), got " + std::to_string(index));
    spec.index = static_cast<int>(index);
    spec.count = static_cast<int>(count);
    return spec;
}

} // namespace cli
