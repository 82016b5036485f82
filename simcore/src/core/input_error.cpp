#include "simcore/core/input_error.h"

namespace simcore {

std::string InputError::format(
    const std::string& file, int line, const std::string& element, const std::string& message)
{
    std::string s = file.empty() ? std::string("<input>") : file;
    if (line > 0) {
        s.push_back(':');
        s.append(std::to_string(line));
    }
    s.append(": ");
    if (!element.empty()) {
        s.append("element <");
        s.append(element);
        s.append(">: ");
    }
    s.append(message);
    return s;
}

InputError::InputError(std::string file, int line, std::string element, std::string message)
    : std::runtime_error(format(file, line, element, message)),
      mFile(std::move(file)),
      mLine(line),
      mElement(std::move(element)),
      mMessage(std::move(message))
{
}

} // namespace simcore
