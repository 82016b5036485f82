// libFuzzer target: the simulation_input reader. See tests/fuzz/README.md.
#include "simcore/formats/crs_io.h"
#include "fuzz_common.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    return fuzz::run(data, size, [](const std::string& t) { (void)simcore::parseSimulationInput(t, "fuzz.xml"); });
}
