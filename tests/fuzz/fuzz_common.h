#pragma once
// Shared body of the libFuzzer targets: feed the bytes to one reader and
// accept only the documented failure (an InputError / runtime_error with a
// message). Any other exception escapes and aborts, which libFuzzer reports
// as a crash: readers must not throw std::out_of_range, bad_alloc, ...
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>

namespace fuzz {

template <typename F> int run(const std::uint8_t* data, std::size_t size, F&& parse)
{
    // Inputs over 1 MiB only slow the search down; real files are smaller.
    if (size > (1u << 20))
        return -1;
    const std::string text(reinterpret_cast<const char*>(data), size);
    try {
        parse(text);
    } catch (const std::runtime_error& e) {
        // Errors must say what is wrong: an empty message is a defect.
        if (std::string_view(e.what()).empty())
            __builtin_trap();
    }
    return 0;
}

} // namespace fuzz
