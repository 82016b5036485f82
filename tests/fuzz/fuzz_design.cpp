// libFuzzer target: the project's design file (.rsim). See tests/fuzz/README.md.
#include "designer/formats/design_file.h"
#include "fuzz_common.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    return fuzz::run(data, size, [](const std::string& t) {
        const designer::Project d = designer::parseProject(t, "fuzz.rsim");
        // A design that loaded must also turn into a simulation case (the
        // CLI does this straight after loading): a design that cannot fly
        // is the documented std::invalid_argument, with a message.
        std::vector<std::string> warnings;
        try {
            (void)d.flightCase(-1, &warnings);
            (void)d.uncertaintyFor(-1);
        } catch (const std::invalid_argument& e) {
            if (std::string_view(e.what()).empty())
                __builtin_trap();
        }
    });
}
