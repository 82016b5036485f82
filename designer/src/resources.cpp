#include "designer/resources.h"

#include "designer/formats/data_directories.h"

namespace designer {

std::string resourcesDirectory() { return dataDirectories().resources.string(); }

std::string resourcePath(const std::string& sub) { return (dataDirectories().resources / sub).string(); }

std::string examplesDirectory() { return resourcePath("examples"); }

} // namespace designer
