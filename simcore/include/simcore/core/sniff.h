#pragma once
// The one guess of the project at a text file's kind: the readers that take
// either the original system's XML or a CSV table (wind profiles, trajectory
// files) ask it, and so does the motor reader for a file named neither .eng
// nor .rse (RockSim XML or RASP text).
#include <string_view>

namespace simcore {

/// True if `text` is XML: its first character after an optional UTF-8 byte
/// order mark and any spaces, tabs and line ends is '<'. A CSV or other text
/// table never starts so; an empty or blank text is not XML.
bool looksLikeXml(std::string_view text);

} // namespace simcore
