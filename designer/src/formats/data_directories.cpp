#include "designer/formats/data_directories.h"

#include <cstdlib>
#include <system_error>

// Set for this file only by designer/CMakeLists.txt (the other sources stay
// independent of the tree they are built in).
#ifndef ROCKETSIM_BUILD_DIR
#error "ROCKETSIM_BUILD_DIR, ROCKETSIM_SOURCE_DIR and the ROCKETSIM_INSTALL_* paths come from CMake"
#endif

namespace designer {

namespace fs = std::filesystem;

namespace {

// `path` is `dir` or lies below it (both absolute, compared lexically after
// normalisation so that symbolic links in the build path do not matter more
// than the user typed them).
bool isInside(const fs::path& path, const fs::path& dir)
{
    const fs::path rel = path.lexically_normal().lexically_relative(dir.lexically_normal());
    return !rel.empty() && *rel.begin() != "..";
}

// The install prefix of an executable in <prefix>/<bindir>: one level up per
// component of bindir ("bin" -> one).
fs::path prefixOf(const fs::path& exe)
{
    fs::path prefix = exe.parent_path();
    const fs::path bindir = ROCKETSIM_INSTALL_BINDIR;
    if (bindir.is_absolute())
        return fs::path(ROCKETSIM_INSTALL_PREFIX);
    for (const auto& part : bindir.lexically_normal())
        if (!part.empty() && part != ".")
            prefix = prefix.parent_path();
    return prefix;
}

// A GNUInstallDirs directory (relative to the prefix unless absolute).
fs::path under(const fs::path& prefix, const char* dir)
{
    const fs::path d = dir;
    return d.is_absolute() ? d : prefix / d;
}

} // namespace

DataDirectories dataDirectoriesFor(const fs::path& exe)
{
    const fs::path prefix = prefixOf(exe);
    const fs::path data = under(prefix, ROCKETSIM_INSTALL_DATADIR) / "rocketsim";
    DataDirectories d;
    std::error_code ec;
    // The installed layout wins wherever it exists (also for a scratch
    // install inside the build directory); the build tree's is used only by
    // programs inside the build directory that have no installed data.
    if (!fs::is_directory(data, ec) && isInside(exe, ROCKETSIM_BUILD_DIR)) {
        d.resources = fs::path(ROCKETSIM_SOURCE_DIR) / "resources";
        d.documentation = fs::path(ROCKETSIM_SOURCE_DIR) / "docs";
        return d;
    }
    d.resources = data;
    d.documentation = under(prefix, ROCKETSIM_INSTALL_DOCDIR);
    d.translations = data / "translations";
    return d;
}

DataDirectories dataDirectories()
{
    std::error_code ec;
    fs::path exe = fs::read_symlink("/proc/self/exe", ec);
    // Without /proc the build tree's layout is the only one known.
    if (ec)
        exe = fs::path(ROCKETSIM_BUILD_DIR) / "rocketsim";
    DataDirectories d = dataDirectoriesFor(exe);
    if (const char* r = std::getenv("ROCKETSIM_RESOURCES_DIR"); r && *r)
        d.resources = r;
    return d;
}

} // namespace designer
