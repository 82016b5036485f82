#pragma once
// A small JSON value type for the CLI's summaries and the shard files,
// read and written by nlohmann-json (src/core/json.cpp). Object keys keep
// insertion order so the output is stable (byte-identical runs compare
// equal); numbers are doubles, written in the shortest form that reads back
// to the same double, whole numbers without a fraction.
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <variant>
#include <vector>

namespace simcore {

class Json {
public:
    using Array = std::vector<Json>;
    using Object = std::vector<std::pair<std::string, Json>>;

    Json() : mValue(nullptr) {}
    Json(std::nullptr_t) : mValue(nullptr) {}
    Json(bool b) : mValue(b) {}
    Json(int v) : mValue(static_cast<double>(v)) {}
    Json(long v) : mValue(static_cast<double>(v)) {}
    Json(long long v) : mValue(static_cast<double>(v)) {}
    Json(unsigned v) : mValue(static_cast<double>(v)) {}
    Json(unsigned long v) : mValue(static_cast<double>(v)) {}
    Json(double v) : mValue(v) {}
    Json(const char* s) : mValue(std::string(s)) {}
    Json(std::string s) : mValue(std::move(s)) {}
    Json(Array a) : mValue(std::move(a)) {}
    Json(Object o) : mValue(std::move(o)) {}

    static Json array() { return Json(Array{}); }
    static Json object() { return Json(Object{}); }

    bool isNull() const { return std::holds_alternative<std::nullptr_t>(mValue); }
    bool isBool() const { return std::holds_alternative<bool>(mValue); }
    bool isNumber() const { return std::holds_alternative<double>(mValue); }
    bool isString() const { return std::holds_alternative<std::string>(mValue); }
    bool isArray() const { return std::holds_alternative<Array>(mValue); }
    bool isObject() const { return std::holds_alternative<Object>(mValue); }

    bool toBool() const { return std::get<bool>(mValue); }
    double toNumber() const { return std::get<double>(mValue); }
    const std::string& toString() const { return std::get<std::string>(mValue); }
    const Array& toArray() const { return std::get<Array>(mValue); }
    Array& toArray() { return std::get<Array>(mValue); }
    const Object& toObject() const { return std::get<Object>(mValue); }

    /// Object access: inserts a null member if missing (object only).
    Json& operator[](const std::string& key);
    /// Object lookup; nullptr if missing or not an object.
    const Json* find(const std::string& key) const;
    void push(Json v) { std::get<Array>(mValue).push_back(std::move(v)); }

    /// Serialise; indent < 0 = compact, else indented and ending in a
    /// newline. Non-finite numbers are written as null, invalid UTF-8 as
    /// U+FFFD.
    std::string dump(int indent = 2) const;
    /// Parse (strict JSON, at most 200 levels deep); throws
    /// std::runtime_error "JSON line L, column C (byte B): what" on bad input.
    static Json parse(const std::string& text);

private:
    std::variant<std::nullptr_t, bool, double, std::string, Array, Object> mValue;
};

} // namespace simcore
