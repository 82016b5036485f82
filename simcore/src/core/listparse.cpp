#include "simcore/core/listparse.h"

#include <charconv>
#include <cmath>

#include "simcore/core/input_error.h"

namespace simcore {

namespace {

bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v'; }

std::string_view trim(std::string_view s)
{
    while (!s.empty() && isSpace(s.front()))
        s.remove_prefix(1);
    while (!s.empty() && isSpace(s.back()))
        s.remove_suffix(1);
    return s;
}

std::string shown(std::string_view s)
{
    constexpr std::size_t kMax = 40;
    std::string r(s.substr(0, kMax));
    if (s.size() > kMax)
        r += "...";
    return r;
}

// Line of offset `pos` in `text`, counting from src.line.
int lineAt(std::string_view text, std::size_t pos, const ListSource& src)
{
    if (src.line <= 0)
        return 0;
    int line = src.line;
    for (std::size_t i = 0; i < pos && i < text.size(); ++i)
        if (text[i] == '\n')
            ++line;
    return line;
}

// Parse the values of one row [begin, end) of `text`, appending to out.
void parseRow(
    std::string_view text, std::size_t begin, std::size_t end, const ListSource& src, std::vector<double>& out)
{
    std::size_t start = begin;
    int index = 0;
    while (true) {
        std::size_t comma = text.find(',', start);
        if (comma == std::string_view::npos || comma > end)
            comma = end;
        const std::string_view raw = text.substr(start, comma - start);
        const std::string_view tok = trim(raw);
        // Position of the token (or of the gap) for the line number.
        const std::size_t at = start + static_cast<std::size_t>(tok.empty() ? 0 : (tok.data() - raw.data()));
        if (tok.empty())
            throw InputError(src.file, lineAt(text, at, src), src.element,
                "empty value at position " + std::to_string(index + 1) + " (two separators in a row?)");
        double v = 0.0;
        if (!parseDouble(tok, &v)) {
            double probe = 0.0;
            const char* b = tok.data();
            auto r = std::from_chars(b[0] == '+' ? b + 1 : b, b + tok.size(), probe);
            const bool nonFinite = r.ec == std::errc() && r.ptr == b + tok.size() && !std::isfinite(probe);
            throw InputError(src.file, lineAt(text, at, src), src.element,
                (nonFinite ? "value is not finite: '" : "not a number: '") + shown(tok) + "' at position " +
                    std::to_string(index + 1));
        }
        out.push_back(v);
        ++index;
        if (comma >= end)
            break;
        start = comma + 1;
    }
}

} // namespace

bool parseDouble(std::string_view s, double* out)
{
    if (s.empty())
        return false;
    const char* b = s.data();
    const char* e = b + s.size();
    if (*b == '+')
        ++b;
    if (b == e)
        return false;
    double v = 0.0;
    auto r = std::from_chars(b, e, v);
    if (r.ec != std::errc() || r.ptr != e)
        return false;
    if (!std::isfinite(v))
        return false;
    *out = v;
    return true;
}

std::vector<double> parseNumberList(std::string_view text, const ListSource& src)
{
    std::vector<double> out;
    const std::string_view t = trim(text);
    if (t.empty())
        return out;
    const std::size_t base = static_cast<std::size_t>(t.data() - text.data());
    std::size_t end = t.size();
    if (t.back() == ';')
        --end;
    const std::size_t semi = t.find(';');
    if (semi < end)
        throw InputError(src.file, lineAt(text, base + semi, src), src.element,
            "unexpected ';' inside a list (';' may only end the list)");
    if (trim(t.substr(0, end)).empty())
        return out;
    parseRow(text, base, base + end, src, out);
    return out;
}

std::vector<std::vector<double>> parseNumberTable(
    std::string_view text, const ListSource& src, std::vector<int>* rowLines)
{
    std::vector<std::vector<double>> rows;
    std::size_t start = 0;
    while (start < text.size()) {
        std::size_t semi = text.find(';', start);
        const bool last = semi == std::string_view::npos;
        if (last)
            semi = text.size();
        const std::string_view row = text.substr(start, semi - start);
        if (trim(row).empty()) {
            if (!last)
                throw InputError(
                    src.file, lineAt(text, semi, src), src.element, "empty row " + std::to_string(rows.size() + 1));
        } else {
            std::vector<double> r;
            parseRow(text, start, semi, src, r);
            if (rowLines) {
                std::size_t first = start;
                while (first < semi && isSpace(text[first]))
                    ++first;
                rowLines->push_back(lineAt(text, first, src));
            }
            rows.push_back(std::move(r));
        }
        start = semi + 1;
    }
    return rows;
}

double parseNumber(std::string_view text, const ListSource& src)
{
    std::string_view t = trim(text);
    if (!t.empty() && t.back() == ';')
        t = trim(t.substr(0, t.size() - 1));
    if (t.empty())
        throw InputError(src.file, src.line, src.element, "empty value (a number is expected)");
    double v = 0.0;
    if (!parseDouble(t, &v))
        throw InputError(src.file, lineAt(text, static_cast<std::size_t>(t.data() - text.data()), src), src.element,
            "not a finite number: '" + shown(t) + "'");
    return v;
}

namespace {

// Shortest exact text; whole numbers below 1e15 in plain digits ("1000000",
// not "1e+06"), as the original's writers did.
char* writeNumber(char* buf, char* end, double v)
{
    if (v == std::floor(v) && std::abs(v) < 1e15)
        return std::to_chars(buf, end, v, std::chars_format::fixed).ptr;
    return std::to_chars(buf, end, v).ptr;
}

} // namespace

std::string formatNumber(double v)
{
    char buf[64];
    char* e = writeNumber(buf, buf + sizeof buf, v);
    return std::string(buf, e);
}

std::string formatNumberList(const std::vector<double>& v)
{
    std::string s;
    s.reserve(v.size() * 12);
    char buf[64];
    for (std::size_t i = 0; i < v.size(); ++i) {
        if (i)
            s += ", ";
        s.append(buf, writeNumber(buf, buf + sizeof buf, v[i]));
    }
    s += ';';
    return s;
}

} // namespace simcore
