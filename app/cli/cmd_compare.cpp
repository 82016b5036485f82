#include <cstdio>

#include "commands.h"

namespace cli {

// Placeholder until the 'compare' command is implemented.
int cmdCompare(const Args&)
{
    std::fputs("rocketsim-cli compare: not implemented yet\n", stderr);
    return 2;
}

} // namespace cli
