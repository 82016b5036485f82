#include "crs_xml_util.h"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

namespace simcore::crsxml {

std::string readFile(const std::string& path)
{
    std::ifstream in(path, std::ios::binary);
    if (!in)
        throw InputError(path, 0, "", std::string("cannot open file: ") + std::strerror(errno));
    std::ostringstream ss;
    ss << in.rdbuf();
    if (in.bad())
        throw InputError(path, 0, "", "read error");
    return ss.str();
}

void parse(tinyxml2::XMLDocument& doc, const std::string& text, const std::string& file)
{
    if (doc.Parse(text.data(), text.size()) == tinyxml2::XML_SUCCESS)
        return;
    // tinyxml2's ErrorStr() reads "Error=NAME ErrorID=N (0xN) Line number=L: detail";
    // keep only the detail (e.g. "XMLElement name=SimulationSettings").
    std::string detail = doc.ErrorStr() ? doc.ErrorStr() : "";
    const auto ln = detail.find("Line number=");
    const auto colon = ln == std::string::npos ? std::string::npos : detail.find(": ", ln);
    detail = colon == std::string::npos ? std::string() : detail.substr(colon + 2);
    std::string element;
    if (const auto n = detail.find("name="); n != std::string::npos)
        element = detail.substr(n + 5);
    std::string msg;
    switch (doc.ErrorID()) {
    case tinyxml2::XML_ERROR_EMPTY_DOCUMENT:
        msg = "empty file (no XML element)";
        break;
    case tinyxml2::XML_ERROR_MISMATCHED_ELEMENT:
        msg = "malformed XML: the element is not closed where its parent ends (mismatched end tag)";
        break;
    case tinyxml2::XML_ERROR_PARSING_TEXT:
    case tinyxml2::XML_ERROR_PARSING_ELEMENT:
    case tinyxml2::XML_ERROR_PARSING:
        msg = "malformed XML: unexpected end of file or a stray '<' (truncated file?)";
        break;
    default:
        msg = std::string("malformed XML: ") + doc.ErrorName() + (detail.empty() ? "" : " (" + detail + ")");
        break;
    }
    throw InputError(file, doc.ErrorLineNum(), element, msg);
}

const tinyxml2::XMLElement* root(const tinyxml2::XMLDocument& doc, const char* name, const std::string& file)
{
    const tinyxml2::XMLElement* r = doc.RootElement();
    if (!r)
        throw InputError(file, 0, name, "no root element (empty file?)");
    if (std::strcmp(r->Name(), name) != 0)
        throw InputError(
            file, r->GetLineNum(), r->Name(), std::string("unexpected root element; expected <") + name + ">");
    return r;
}

const tinyxml2::XMLElement* child(const tinyxml2::XMLElement* parent, const char* name, const std::string& file)
{
    const tinyxml2::XMLElement* c = parent->FirstChildElement(name);
    if (!c)
        throw InputError(
            file, parent->GetLineNum(), name, std::string("missing (required inside <") + parent->Name() + ">)");
    return c;
}

std::vector<double> list(const tinyxml2::XMLElement* e, const std::string& file)
{
    return parseNumberList(text(e), source(e, file));
}

double number(const tinyxml2::XMLElement* e, const std::string& file) { return parseNumber(text(e), source(e, file)); }

bool boolean(const tinyxml2::XMLElement* e, const std::string& file)
{
    std::string t = text(e);
    std::string s;
    for (char c : t)
        if (c != ' ' && c != '\t' && c != '\n' && c != '\r')
            s += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (s == "true" || s == "1" || s == "yes")
        return true;
    if (s == "false" || s == "0" || s == "no")
        return false;
    fail(e, file, "expected true or false, got '" + t + "'");
}

long integer(const tinyxml2::XMLElement* e, const std::string& file)
{
    const double v = number(e, file);
    if (v < -2e9 || v > 2e9 || v != static_cast<double>(static_cast<long>(v)))
        fail(e, file, "expected an integer, got '" + text(e) + "'");
    return static_cast<long>(v);
}

void requireIncreasing(const std::vector<double>& v, const tinyxml2::XMLElement* e, const std::string& file)
{
    for (std::size_t i = 1; i < v.size(); ++i)
        if (!(v[i] > v[i - 1]))
            fail(e, file,
                "values must increase strictly: value " + std::to_string(i + 1) + " (" + formatNumber(v[i]) +
                    ") follows " + formatNumber(v[i - 1]));
}

void requirePositive(
    const std::vector<double>& v, const tinyxml2::XMLElement* e, const std::string& file, bool allowZero)
{
    for (std::size_t i = 0; i < v.size(); ++i)
        if (allowZero ? !(v[i] >= 0.0) : !(v[i] > 0.0))
            fail(e, file,
                "value " + std::to_string(i + 1) + " (" + formatNumber(v[i]) + ") must be " +
                    (allowZero ? "non-negative" : "positive"));
}

void requireLength(const std::vector<double>& v, std::size_t n, const tinyxml2::XMLElement* e, const std::string& file,
    const std::string& refName)
{
    if (v.size() != n)
        fail(e, file, "has " + std::to_string(v.size()) + " values but <" + refName + "> has " + std::to_string(n));
}

} // namespace simcore::crsxml
