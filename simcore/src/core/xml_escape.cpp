// Written by hand: tinyxml2 escapes only inside its own XMLPrinter, and the
// writers here build their text directly (byte-for-byte the original's layout).
#include "simcore/core/xml_escape.h"

namespace simcore {

std::string xmlEscape(std::string_view s, XmlContext context)
{
    const bool attribute = context == XmlContext::Attribute;
    std::string out;
    out.reserve(s.size());
    for (char c : s) {
        switch (c) {
        case '&':
            out += "&amp;";
            break;
        case '<':
            out += "&lt;";
            break;
        case '>':
            out += "&gt;";
            break;
        case '"':
            out += attribute ? "&quot;" : "\"";
            break;
        case '\n':
            out += attribute ? "&#10;" : "\n";
            break;
        case '\t':
            out += attribute ? "&#9;" : "\t";
            break;
        case '\r':
            out += attribute ? "&#13;" : "\r";
            break;
        default:
            out += c;
        }
    }
    return out;
}

} // namespace simcore
