// libFuzzer target: the rse reader. See tests/fuzz/README.md.
#include "designer/motors/motor.h"
#include "fuzz_common.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    return fuzz::run(data, size, [](const std::string& t) { (void)designer::parseRse(t, "fuzz.rse"); });
}
