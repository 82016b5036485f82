// libFuzzer target: drag curve CSV (Mach, CD). The reader takes a path, so
// the bytes go to a per-process file. See tests/fuzz/README.md.
#include <fstream>
#include <unistd.h>

#include "designer/physics/vehicle_tables.h"
#include "fuzz_common.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    static const std::string path = "/tmp/rocketsim_fuzz_drag_" + std::to_string(::getpid()) + ".csv";
    return fuzz::run(data, size, [](const std::string& t) {
        {
            std::ofstream out(path, std::ios::binary | std::ios::trunc);
            out.write(t.data(), static_cast<std::streamsize>(t.size()));
        }
        (void)designer::readDragCurveCsv(path);
    });
}
