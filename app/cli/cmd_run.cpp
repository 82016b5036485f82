#include <cstdio>

#include "commands.h"

namespace cli {

// Placeholder until the 'run' command is implemented.
int cmdRun(const Args&)
{
    std::fputs("rocketsim-cli run: not implemented yet\n", stderr);
    return 2;
}

} // namespace cli
