#include <cstdio>

#include "commands.h"

namespace cli {

// Placeholder until the 'merge' command is implemented.
int cmdMerge(const Args&)
{
    std::fputs("rocketsim-cli merge: not implemented yet\n", stderr);
    return 2;
}

} // namespace cli
