#include "simcore/core/version.h"

#include "rocketsim_version.h" // generated from cmake/version.h.in

namespace simcore {
const char* version() { return ROCKETSIM_VERSION; }
} // namespace simcore
