// libFuzzer target: shard files (rocketsim-cli run --shard K/M output, read
// by merge). The reader takes a path, so the bytes go to a per-process file.
// See tests/fuzz/README.md.
#include <fstream>
#include <unistd.h>

#include "simcore/formats/shard_io.h"
#include "fuzz_common.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    static const std::string path = "/tmp/rocketsim_fuzz_shard_" + std::to_string(::getpid()) + ".shard";
    return fuzz::run(data, size, [](const std::string& t) {
        {
            std::ofstream out(path, std::ios::binary | std::ios::trunc);
            out.write(t.data(), static_cast<std::streamsize>(t.size()));
        }
        const simcore::ShardFile f = simcore::readShardFile(path);
        // The located sections must lie inside the file: stream them.
        std::size_t n = 0;
        simcore::streamFileRange(f.csv, [&](std::string_view s) { n += s.size(); });
        simcore::streamFileRange(f.xml, [&](std::string_view s) { n += s.size(); });
        if (n > t.size())
            __builtin_trap();
        // The record blob on its own (the MPI path reads it from memory).
        (void)simcore::deserialiseRunRecords(t, "fuzz.bin");
    });
}
