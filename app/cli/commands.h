#pragma once
// The sub-commands of rocketsim-cli. Each takes the arguments after its
// name and returns the process exit status: 0 success, 1 a run-time failure
// (a flight or ensemble that failed), 2 bad usage or bad input (a message
// naming the file, element and line has been printed to stderr).
#include <string>
#include <vector>

namespace cli {

using Args = std::vector<std::string>;

int cmdRun(const Args& args);     // cmd_run.cpp
int cmdInspect(const Args& args); // cmd_inspect.cpp
int cmdCompare(const Args& args); // cmd_compare.cpp
int cmdStudy(const Args& args);   // cmd_study.cpp
int cmdRender(const Args& args);  // cmd_render.cpp
int cmdMerge(const Args& args);   // cmd_merge.cpp
int cmdWeather(const Args& args); // cmd_weather.cpp

} // namespace cli
