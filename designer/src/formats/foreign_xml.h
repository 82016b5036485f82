#pragma once
// Shared reading helpers of the RockSim and RASAero importers: element
// texts as numbers with errors naming file, line and element.
#include <cmath>
#include <cstdlib>
#include <string>

#include <tinyxml2.h>

#include "designer/formats/foreign_design.h"

namespace designer::foreign {

using tinyxml2::XMLElement;

inline std::string trim(const char* s)
{
    if (!s)
        return {};
    std::string t(s);
    const auto b = t.find_first_not_of(" \t\r\n");
    if (b == std::string::npos)
        return {};
    const auto e = t.find_last_not_of(" \t\r\n");
    return t.substr(b, e - b + 1);
}

class XmlReader {
public:
    explicit XmlReader(std::string file) : mFile(std::move(file)) {}
    const std::string& file() const { return mFile; }

    [[noreturn]] void fail(const XMLElement* e, const std::string& msg) const
    {
        throw ForeignFileError(mFile, e ? e->GetLineNum() : 0, e ? e->Name() : "", msg);
    }
    std::string where(const XMLElement* e) const
    {
        return mFile + ":" + std::to_string(e ? e->GetLineNum() : 0) + ": " + (e ? e->Name() : "");
    }

    /// Parse `xml` into `doc` and return its root element, which must be
    /// <rootTag>; otherwise throw naming the file and line ("not a
    /// `what` document (expected <rootTag>)").
    const XMLElement* root(
        tinyxml2::XMLDocument& doc, const std::string& xml, const char* rootTag, const char* what) const
    {
        if (doc.Parse(xml.data(), xml.size()) != tinyxml2::XML_SUCCESS)
            throw ForeignFileError(
                mFile, doc.ErrorLineNum(), "", std::string("malformed XML: ") + (doc.ErrorStr() ? doc.ErrorStr() : ""));
        const XMLElement* r = doc.RootElement();
        if (!r || std::string(r->Name()) != rootTag)
            throw ForeignFileError(mFile, r ? r->GetLineNum() : 1, r ? r->Name() : "",
                std::string("not a ") + what + " document (expected <" + rootTag + ">)");
        return r;
    }
    static const XMLElement* child(const XMLElement* e, const char* tag) { return e->FirstChildElement(tag); }
    static std::string text(const XMLElement* e, const char* tag)
    {
        const XMLElement* c = e->FirstChildElement(tag);
        return c ? trim(c->GetText()) : std::string();
    }
    double parse(const XMLElement* at, const std::string& s) const
    {
        char* end = nullptr;
        const double v = std::strtod(s.c_str(), &end);
        if (s.empty() || end != s.c_str() + s.size())
            fail(at, "'" + s + "' is not a number");
        if (!std::isfinite(v))
            fail(at, "value is not finite ('" + s + "')");
        return v;
    }
    /// Number in child `tag` times `scale`; `def` (unscaled) if absent or empty.
    double num(const XMLElement* e, const char* tag, double def, double scale = 1.0, bool nonNegative = true) const
    {
        const XMLElement* c = e->FirstChildElement(tag);
        if (!c)
            return def;
        const std::string t = trim(c->GetText());
        if (t.empty())
            return def;
        const double v = parse(c, t);
        if (nonNegative && v < 0.0)
            fail(c, "negative value " + t);
        return v * scale;
    }
    int integer(const XMLElement* e, const char* tag, int def) const
    {
        const double v = num(e, tag, def, 1.0, false);
        if (v < -1e6 || v > 1e6 || v != std::floor(v))
            fail(child(e, tag), "'" + text(e, tag) + "' is not a whole number");
        return static_cast<int>(v);
    }

private:
    std::string mFile;
};

} // namespace designer::foreign
