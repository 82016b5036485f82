// libFuzzer target: the output_xml reader. See tests/fuzz/README.md.
#include "simcore/formats/output_xml.h"
#include "fuzz_common.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    return fuzz::run(data, size, [](const std::string& t) { (void)simcore::parseSimulationOutput(t, "fuzz.xml"); });
}
