#include "designer/formats/foreign_design.h"

namespace designer {

ForeignFileError::ForeignFileError(std::string file, int line, std::string element, const std::string& message)
    : std::runtime_error(
          file + ":" + std::to_string(line) + ": " + (element.empty() ? "" : "<" + element + ">: ") + message),
      mFile(std::move(file)),
      mLine(line),
      mElement(std::move(element))
{
}

} // namespace designer
