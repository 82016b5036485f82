#include <cstdio>

#include "commands.h"

namespace cli {

// Placeholder until the 'study' command is implemented.
int cmdStudy(const Args&)
{
    std::fputs("rocketsim-cli study: not implemented yet\n", stderr);
    return 2;
}

} // namespace cli
