#pragma once
// The one XML escape of the project: every writer of XML (the original
// system's files, design files, KML) calls it instead of its own.
#include <string>
#include <string_view>

namespace simcore {

/// Where the escaped string goes.
enum class XmlContext {
    Text,      ///< element text: escapes &, < and >
    Attribute, ///< a double-quoted attribute value: also ", and tab, newline and
               ///< carriage return as character references (which attribute-value
               ///< normalisation would otherwise turn into spaces)
};

/// `s` with the characters that `context` requires escaped; every other byte
/// (UTF-8 included) is copied unchanged.
std::string xmlEscape(std::string_view s, XmlContext context = XmlContext::Text);

} // namespace simcore
