#include "simcore/core/json.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <nlohmann/json.hpp>

// The JSON grammar, string escapes, UTF-8/UTF-16 decoding and the shortest
// round-trip number format are nlohmann-json's. This file only converts
// between simcore::Json (the value type the programs build summaries and
// shard headers with) and that library: its SAX interface builds the value
// while parsing, an ordered_json (insertion-ordered keys) is what is dumped.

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

namespace {

using Ordered = nlohmann::ordered_json;

// Whole numbers (counts, seeds, zero offsets) are written without a
// fraction ("4", not "4.0"), the form the summaries have always had;
// non-finite numbers become null (JSON has no NaN or infinity).
Ordered toLibrary(const Json& j)
{
    if (j.isNull())
        return nullptr;
    if (j.isBool())
        return j.toBool();
    if (j.isNumber()) {
        const double v = j.toNumber();
        if (!std::isfinite(v))
            return nullptr;
        if (v == std::floor(v) && std::fabs(v) < 1e15)
            return static_cast<std::int64_t>(v);
        return v;
    }
    if (j.isString())
        return j.toString();
    if (j.isArray()) {
        Ordered a = Ordered::array();
        for (const Json& e : j.toArray())
            a.push_back(toLibrary(e));
        return a;
    }
    Ordered o = Ordered::object();
    for (const auto& [k, v] : j.toObject())
        o[k] = toLibrary(v);
    return o;
}

// Builds a Json while nlohmann-json parses. Every number becomes a double
// (the value type has one number type). Nesting is limited so that the
// recursive Json destructor and dump stay within the stack on hostile input.
class Builder : public nlohmann::json_sax<nlohmann::json> {
public:
    explicit Builder(const std::string& text) : mText(text) {}

    Json result;

    bool null() override { return put(Json()); }
    bool boolean(bool v) override { return put(Json(v)); }
    bool number_integer(number_integer_t v) override { return put(Json(static_cast<double>(v))); }
    bool number_unsigned(number_unsigned_t v) override { return put(Json(static_cast<double>(v))); }
    bool number_float(number_float_t v, const string_t&) override { return put(Json(v)); }
    bool string(string_t& v) override { return put(Json(std::move(v))); }
    bool binary(binary_t&) override { return put(Json()); } // not produced by the text parser
    bool start_object(std::size_t) override { return open(Json::object()); }
    bool key(string_t& k) override
    {
        mKey = std::move(k);
        return true;
    }
    bool end_object() override { return close(); }
    bool start_array(std::size_t) override { return open(Json::array()); }
    bool end_array() override { return close(); }
    bool parse_error(std::size_t position, const std::string&, const nlohmann::detail::exception& e) override
    {
        // The library's message after its own "[json.exception...] parse
        // error at line L, column C: " prefix; line and column are counted
        // here, from the byte offset, the same way for every error.
        std::string what = e.what();
        if (const auto at = what.find(": "); what.rfind("[json.exception", 0) == 0 && at != std::string::npos)
            what = what.substr(at + 2);
        fail(position, what);
    }

private:
    static constexpr int kMaxDepth = 200;

    [[noreturn]] void fail(std::size_t position, const std::string& what) const
    {
        // position counts the bytes read, including the offending one
        const std::size_t end = std::min(position > 0 ? position - 1 : 0, mText.size());
        int line = 1, col = 1;
        for (std::size_t k = 0; k < end; ++k) {
            if (mText[k] == '\n') {
                ++line;
                col = 1;
            } else
                ++col;
        }
        throw std::runtime_error("JSON line " + std::to_string(line) + ", column " + std::to_string(col) + " (byte " +
            std::to_string(end) + "): " + what);
    }
    // Stores v in the innermost open container (or as the result).
    Json* place(Json v)
    {
        if (mStack.empty()) {
            result = std::move(v);
            return &result;
        }
        Json& top = *mStack.back();
        if (top.isArray()) {
            top.push(std::move(v));
            return &top.toArray().back();
        }
        Json& slot = top[mKey];
        slot = std::move(v);
        return &slot;
    }
    bool put(Json v)
    {
        place(std::move(v));
        return true;
    }
    bool open(Json container)
    {
        if (static_cast<int>(mStack.size()) >= kMaxDepth)
            throw std::runtime_error("JSON: nesting deeper than " + std::to_string(kMaxDepth) + " levels");
        mStack.push_back(place(std::move(container)));
        return true;
    }
    bool close()
    {
        mStack.pop_back();
        return true;
    }

    const std::string& mText;
    std::vector<Json*> mStack; // open containers; stable, since only the innermost grows
    std::string mKey;
};

} // namespace

std::string Json::dump(int indent) const
{
    // Invalid UTF-8 (a file name in another encoding) is replaced by U+FFFD
    // rather than failing the whole summary.
    std::string out = toLibrary(*this).dump(indent, ' ', false, nlohmann::ordered_json::error_handler_t::replace);
    if (indent >= 0)
        out += '\n';
    return out;
}

Json Json::parse(const std::string& text)
{
    Builder b(text);
    nlohmann::json::sax_parse(text, &b);
    return std::move(b.result);
}

} // namespace simcore
