// libFuzzer target: RockSim .rkt import (XML). See tests/fuzz/README.md.
#include "designer/formats/rocksim_import.h"
#include "fuzz_common.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    return fuzz::run(data, size, [](const std::string& t) { (void)designer::importRockSimData(t, "fuzz.rkt"); });
}
