// rocketsim-cli: the headless front end. See docs/cli.md.
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "args.h"
#include "commands.h"
#include "simcore/core/version.h"

static void usage()
{
    std::fputs(
        "Usage: rocketsim-cli COMMAND [options]\n"
        "Commands:\n"
        "  run INPUT [--runs N] [--seed S] [--threads T] [--xml F] [--csv F] [--summary F.json]\n"
        "      fly a nominal flight or a Monte Carlo ensemble (INPUT: SimulationInput.xml,\n"
        "      a design file .rsim or an OpenRocket .ork)\n"
        "  inspect DESIGN [--json F]      mass, CG, CP, stability of a design at lift-off\n"
        "  compare A.csv B.csv [--sigma K] [--blocks 100,50,20] [--json F]\n"
        "                                 compare two ensembles' sigma volumes (Table 5)\n"
        "  study DIR                      run the bundled four-scenario study of the paper\n"
        "  render INPUT_OR_CSV --png OUT.png [--size WxH] [--view iso|side|top] [--compare OTHER.csv] [--sigma K]\n"
        "  merge SHARD... [--summary F] [--csv F] [--xml F]   join shard files\n"
        "  --version                      print the version and exit\n"
        "  weather FILE [--site LAT,LON] [--time T] [--member K] [--csv OUT.csv]\n"
        "                                 the profile of a weather file at a site (docs/weather.md)\n"
        "Run 'rocketsim-cli COMMAND --help' for a command's options. See docs/cli.md.\n",
        stderr);
}

int main(int argc, char** argv)
{
    if (argc < 2) {
        usage();
        return 2;
    }
    const std::string cmd = argv[1];
    std::vector<std::string> args(argv + 2, argv + argc);
    try {
        if (cmd == "run")
            return cli::cmdRun(args);
        if (cmd == "inspect")
            return cli::cmdInspect(args);
        if (cmd == "compare")
            return cli::cmdCompare(args);
        if (cmd == "study")
            return cli::cmdStudy(args);
        if (cmd == "render")
            return cli::cmdRender(args);
        if (cmd == "merge")
            return cli::cmdMerge(args);
        if (cmd == "--version" || cmd == "-V") {
            std::printf("rocketsim-cli %s\n", simcore::version());
            return 0;
        }
        if (cmd == "weather")
            return cli::cmdWeather(args);
        if (cmd == "--help" || cmd == "-h" || cmd == "help") {
            usage();
            return 0;
        }
        std::fprintf(stderr, "rocketsim-cli: unknown command '%s'\n", cmd.c_str());
        usage();
        return 2;
    } catch (const cli::UsageError& e) {
        std::fprintf(stderr, "rocketsim-cli %s: %s\n", cmd.c_str(), e.what());
        return 2;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "rocketsim-cli %s: error: %s\n", cmd.c_str(), e.what());
        return 2;
    }
}
