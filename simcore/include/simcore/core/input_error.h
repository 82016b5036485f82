#pragma once
// Bad input (malformed file, missing field, bad number, NaN, inconsistent
// table) reported with where it is: what() reads
//   "FILE:LINE: element <Name>: message"
// (":LINE" left out when the line is unknown (0), "element <Name>: " when no
// element is concerned). Every reader in simcore throws this.
#include <stdexcept>
#include <string>

namespace simcore {

class InputError : public std::runtime_error {
public:
    InputError(std::string file, int line, std::string element, std::string message);

    const std::string& file() const { return mFile; }
    int line() const { return mLine; }                      ///< 1-based; 0 = unknown
    const std::string& element() const { return mElement; } ///< XML element or CSV column; may be empty
    const std::string& message() const { return mMessage; }

    /// Compose the what() text from the parts.
    static std::string format(
        const std::string& file, int line, const std::string& element, const std::string& message);

private:
    std::string mFile;
    int mLine;
    std::string mElement;
    std::string mMessage;
};

} // namespace simcore
