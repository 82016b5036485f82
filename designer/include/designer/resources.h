#pragma once
// Where the bundled resources (example designs, motor curves) are: the
// directory named by $ROCKETSIM_RESOURCES_DIR, else the source tree's
// resources/ folder the program was built from.
#include <string>

namespace designer {

/// The resources directory (no trailing slash).
std::string resourcesDirectory();
/// resourcesDirectory() + "/" + sub.
std::string resourcePath(const std::string& sub);
/// The bundled example designs (resources/examples/*.rsim) directory.
std::string examplesDirectory();

} // namespace designer
