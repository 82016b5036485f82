#pragma once
// Where the programs find their data: the motor database, the bundled
// examples and study, the documentation and the translations.
//
// An installed program finds them relative to its own location
// (<exe>/../share/rocketsim, <exe>/../share/doc/rocketsim, after the
// install's GNUInstallDirs layout), never in the source tree. A program run
// from its build tree (the tests, `build/app/rocketsim-cli`) uses the source
// tree's resources/ and docs/. The environment variable
// ROCKETSIM_RESOURCES_DIR overrides the resources directory in both cases.
#include <filesystem>
#include <string>

namespace designer {

/// The data directories of a program at a given location.
struct DataDirectories {
    std::filesystem::path resources;     ///< holds motors/, examples/, study/
    std::filesystem::path documentation; ///< the docs/*.md pages
    std::filesystem::path translations;  ///< rocketsim_<lang>.qm; empty in the build tree (embedded there)
};

/// The directories for the executable at `exe`: the installed layout
/// around `exe` (`<prefix>/bin/X` -> `<prefix>/share/rocketsim`,
/// `<prefix>/share/doc/rocketsim`), unless that has no data directory and
/// `exe` lies inside the build directory this program was configured in:
/// then the source tree's resources/ and docs/. Ignores the environment.
DataDirectories dataDirectoriesFor(const std::filesystem::path& exe);

/// dataDirectoriesFor(the running executable, from /proc/self/exe), with
/// resources replaced by $ROCKETSIM_RESOURCES_DIR when that is set.
DataDirectories dataDirectories();

// designer/resources.h gives resourcesDirectory(), resourcePath(sub) and
// examplesDirectory() from dataDirectories().resources.

} // namespace designer
