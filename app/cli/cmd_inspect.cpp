#include <cstdio>

#include "commands.h"

namespace cli {

// Placeholder until the 'inspect' command is implemented.
int cmdInspect(const Args&)
{
    std::fputs("rocketsim-cli inspect: not implemented yet\n", stderr);
    return 2;
}

} // namespace cli
