// libFuzzer target: the JSON reader (shard headers, MPI rank headers). See
// tests/fuzz/README.md.
#include "simcore/core/json.h"
#include "simcore/formats/shard_io.h"
#include "fuzz_common.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    return fuzz::run(data, size, [](const std::string& t) {
        const simcore::Json j = simcore::Json::parse(t);
        (void)simcore::ShardHeader::fromJson(j, "fuzz.json");
    });
}
