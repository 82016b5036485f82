// libFuzzer target: OpenRocket .ork import (zip, gzip or plain XML, told
// apart by their magic bytes). See tests/fuzz/README.md.
#include "designer/formats/ork_import.h"
#include "fuzz_common.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    return fuzz::run(data, size, [](const std::string& t) { (void)designer::importOrkData(t, "fuzz.ork"); });
}
