#include "designer/resources.h"

#include <cstdlib>
#include <filesystem>
#include <system_error>

#ifndef ROCKETSIM_RESOURCES_DIR
#define ROCKETSIM_RESOURCES_DIR "resources"
#endif

namespace designer {

std::string resourcesDirectory()
{
    if (const char* r = std::getenv("ROCKETSIM_RESOURCES_DIR"); r && *r)
        return r;
    return ROCKETSIM_RESOURCES_DIR;
}

std::string resourcePath(const std::string& sub)
{
    namespace fs = std::filesystem;
    if (const char* r = std::getenv("ROCKETSIM_RESOURCES_DIR"); r && *r)
        return std::string(r) + "/" + sub;
    const std::string built = std::string(ROCKETSIM_RESOURCES_DIR) + "/" + sub;
    std::error_code ec;
    if (fs::exists(built, ec))
        return built;
    // A moved or installed program: look beside the executable.
    const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
    if (!ec) {
        for (const fs::path& cand : {exe.parent_path() / "resources" / sub, exe.parent_path() / "../resources" / sub,
                 exe.parent_path() / "../share/rocketsim" / sub})
            if (fs::exists(cand, ec))
                return fs::weakly_canonical(cand, ec).string();
    }
    return built;
}

std::string examplesDirectory() { return resourcePath("examples"); }

} // namespace designer
