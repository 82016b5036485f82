// libFuzzer target: the trajectory_csv reader. See tests/fuzz/README.md.
#include "simcore/formats/csv.h"
#include "fuzz_common.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    return fuzz::run(data, size, [](const std::string& t) { (void)simcore::parseTrajectoryCsv(t, "fuzz.csv"); });
}
