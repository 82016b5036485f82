#include <cstdio>

#include "commands.h"

namespace cli {

// Placeholder until the 'render' command is implemented.
int cmdRender(const Args&)
{
    std::fputs("rocketsim-cli render: not implemented yet\n", stderr);
    return 2;
}

} // namespace cli
