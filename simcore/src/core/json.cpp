#include "simcore/core/json.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>

namespace simcore {

Json& Json::operator[](const std::string& key)
{
    if (isNull())
        mValue = Object{};
    auto& obj = std::get<Object>(mValue);
    for (auto& kv : obj)
        if (kv.first == key)
            return kv.second;
    obj.emplace_back(key, Json());
    return obj.back().second;
}

const Json* Json::find(const std::string& key) const
{
    if (!isObject())
        return nullptr;
    for (const auto& kv : std::get<Object>(mValue))
        if (kv.first == key)
            return &kv.second;
    return nullptr;
}

static void escapeTo(std::string& out, const std::string& s)
{
    out += '"';
    for (unsigned char c : s) {
        switch (c) {
        case '"':
            out += "\\\"";
            break;
        case '\\':
            out += "\\\\";
            break;
        case '\n':
            out += "\\n";
            break;
        case '\r':
            out += "\\r";
            break;
        case '\t':
            out += "\\t";
            break;
        default:
            if (c < 0x20) {
                char buf[8];
                std::snprintf(buf, sizeof buf, "\\u%04x", c);
                out += buf;
            } else {
                out += static_cast<char>(c);
            }
        }
    }
    out += '"';
}

static void numberTo(std::string& out, double v)
{
    if (!std::isfinite(v)) {
        out += "null";
        return;
    }
    if (v == std::floor(v) && std::fabs(v) < 1e15) {
        char buf[32];
        std::snprintf(buf, sizeof buf, "%.0f", v);
        out += buf;
        return;
    }
    // Shortest representation that round-trips.
    char buf[40];
    for (int prec = 15; prec <= 17; ++prec) {
        std::snprintf(buf, sizeof buf, "%.*g", prec, v);
        if (std::strtod(buf, nullptr) == v)
            break;
    }
    out += buf;
}

void Json::dumpTo(std::string& out, int indent, int level) const
{
    auto newline = [&](int lvl) {
        if (indent < 0)
            return;
        out += '\n';
        out.append(static_cast<std::size_t>(indent * lvl), ' ');
    };
    if (isNull())
        out += "null";
    else if (isBool())
        out += toBool() ? "true" : "false";
    else if (isNumber())
        numberTo(out, toNumber());
    else if (isString())
        escapeTo(out, toString());
    else if (isArray()) {
        const auto& a = toArray();
        if (a.empty()) {
            out += "[]";
            return;
        }
        out += '[';
        for (std::size_t i = 0; i < a.size(); ++i) {
            if (i)
                out += ',';
            newline(level + 1);
            a[i].dumpTo(out, indent, level + 1);
        }
        newline(level);
        out += ']';
    } else {
        const auto& o = toObject();
        if (o.empty()) {
            out += "{}";
            return;
        }
        out += '{';
        for (std::size_t i = 0; i < o.size(); ++i) {
            if (i)
                out += ',';
            newline(level + 1);
            escapeTo(out, o[i].first);
            out += indent < 0 ? ":" : ": ";
            o[i].second.dumpTo(out, indent, level + 1);
        }
        newline(level);
        out += '}';
    }
}

std::string Json::dump(int indent) const
{
    std::string out;
    dumpTo(out, indent, 0);
    if (indent >= 0)
        out += '\n';
    return out;
}

namespace {
struct Parser {
    const std::string& s;
    std::size_t i = 0;
    int depth = 0;

    [[noreturn]] void fail(const std::string& what) const
    {
        int line = 1, col = 1;
        for (std::size_t k = 0; k < i && k < s.size(); ++k) {
            if (s[k] == '\n') {
                ++line;
                col = 1;
            } else
                ++col;
        }
        throw std::runtime_error("JSON line " + std::to_string(line) + ", column " + std::to_string(col) + ": " + what);
    }
    void ws()
    {
        while (i < s.size() && (s[i] == ' ' || s[i] == '\n' || s[i] == '\r' || s[i] == '\t'))
            ++i;
    }
    bool lit(const char* w)
    {
        std::size_t n = std::char_traits<char>::length(w);
        if (s.compare(i, n, w) == 0) {
            i += n;
            return true;
        }
        return false;
    }
    Json value()
    {
        if (++depth > 200)
            fail("nesting too deep");
        ws();
        if (i >= s.size())
            fail("unexpected end of input");
        Json v;
        char c = s[i];
        if (c == '{') {
            ++i;
            v = Json::object();
            ws();
            if (i < s.size() && s[i] == '}') {
                ++i;
                --depth;
                return v;
            }
            for (;;) {
                ws();
                if (i >= s.size() || s[i] != '"')
                    fail("expected a string key");
                std::string k = str();
                ws();
                if (i >= s.size() || s[i] != ':')
                    fail("expected ':'");
                ++i;
                v[k] = value();
                ws();
                if (i < s.size() && s[i] == ',') {
                    ++i;
                    continue;
                }
                if (i < s.size() && s[i] == '}') {
                    ++i;
                    break;
                }
                fail("expected ',' or '}'");
            }
        } else if (c == '[') {
            ++i;
            v = Json::array();
            ws();
            if (i < s.size() && s[i] == ']') {
                ++i;
                --depth;
                return v;
            }
            for (;;) {
                v.push(value());
                ws();
                if (i < s.size() && s[i] == ',') {
                    ++i;
                    continue;
                }
                if (i < s.size() && s[i] == ']') {
                    ++i;
                    break;
                }
                fail("expected ',' or ']'");
            }
        } else if (c == '"') {
            v = Json(str());
        } else if (lit("true"))
            v = Json(true);
        else if (lit("false"))
            v = Json(false);
        else if (lit("null"))
            v = Json();
        else {
            const char* b = s.c_str() + i;
            char* e = nullptr;
            double d = std::strtod(b, &e);
            if (e == b)
                fail("unexpected character");
            i += static_cast<std::size_t>(e - b);
            v = Json(d);
        }
        --depth;
        return v;
    }
    std::string str()
    {
        ++i; // opening quote
        std::string out;
        while (i < s.size() && s[i] != '"') {
            char c = s[i++];
            if (c == '\\') {
                if (i >= s.size())
                    fail("bad escape");
                char e = s[i++];
                switch (e) {
                case 'n':
                    out += '\n';
                    break;
                case 't':
                    out += '\t';
                    break;
                case 'r':
                    out += '\r';
                    break;
                case 'b':
                    out += '\b';
                    break;
                case 'f':
                    out += '\f';
                    break;
                case 'u': {
                    // exactly four hex digits (std::stoul would throw
                    // invalid_argument on "zzzz" and accept " +1f")
                    if (i + 4 > s.size())
                        fail("bad \\u escape");
                    unsigned cp = 0;
                    for (int k = 0; k < 4; ++k) {
                        const char h = s[i + k];
                        const int dgt = h >= '0' && h <= '9' ? h - '0'
                            : h >= 'a' && h <= 'f'           ? h - 'a' + 10
                            : h >= 'A' && h <= 'F'           ? h - 'A' + 10
                                                             : -1;
                        if (dgt < 0)
                            fail("bad \\u escape");
                        cp = cp * 16 + static_cast<unsigned>(dgt);
                    }
                    i += 4;
                    if (cp < 0x80)
                        out += static_cast<char>(cp);
                    else if (cp < 0x800) {
                        out += static_cast<char>(0xC0 | (cp >> 6));
                        out += static_cast<char>(0x80 | (cp & 0x3F));
                    } else {
                        out += static_cast<char>(0xE0 | (cp >> 12));
                        out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
                        out += static_cast<char>(0x80 | (cp & 0x3F));
                    }
                    break;
                }
                default:
                    out += e;
                }
            } else
                out += c;
        }
        if (i >= s.size())
            fail("unterminated string");
        ++i;
        return out;
    }
};
} // namespace

Json Json::parse(const std::string& text)
{
    Parser p{text};
    Json v = p.value();
    p.ws();
    if (p.i != text.size())
        p.fail("trailing characters");
    return v;
}

} // namespace simcore
