// libFuzzer target: RASAero II .CDX1 import (XML). See tests/fuzz/README.md.
#include "designer/formats/rasaero.h"
#include "fuzz_common.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    return fuzz::run(data, size, [](const std::string& t) { (void)designer::importRasAeroData(t, "fuzz.CDX1"); });
}
