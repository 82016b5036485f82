// libFuzzer target: the uncertainty reader. See tests/fuzz/README.md.
#include "simcore/ensemble/uncertainty.h"
#include "fuzz_common.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    return fuzz::run(data, size, [](const std::string& t) { (void)simcore::parseUncertaintyXml(t, "fuzz.xml"); });
}
