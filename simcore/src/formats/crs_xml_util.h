#pragma once
// Private helpers shared by the readers of the original system's XML files
// (crs_input.cpp, crs_motor.cpp, wind_io.cpp, output_xml.cpp).
#include <string>
#include <vector>

#include <tinyxml2.h>

#include "simcore/core/input_error.h"
#include "simcore/core/listparse.h"

namespace simcore::crsxml {

/// Read a whole file; InputError (line 0) if it cannot be read.
std::string readFile(const std::string& path);

/// Parse `text` into `doc`; InputError with tinyxml2's line and message.
void parse(tinyxml2::XMLDocument& doc, const std::string& text, const std::string& file);

/// The root element, which must be named `name`.
const tinyxml2::XMLElement* root(const tinyxml2::XMLDocument& doc, const char* name, const std::string& file);

/// A required child; InputError naming the child and the parent's line.
const tinyxml2::XMLElement* child(const tinyxml2::XMLElement* parent, const char* name, const std::string& file);
inline const tinyxml2::XMLElement* optionalChild(const tinyxml2::XMLElement* parent, const char* name)
{
    return parent->FirstChildElement(name);
}

inline ListSource source(const tinyxml2::XMLElement* e, const std::string& file)
{
    return ListSource{file, e->GetLineNum(), e->Name()};
}
inline std::string text(const tinyxml2::XMLElement* e)
{
    const char* t = e->GetText();
    return t ? std::string(t) : std::string();
}

std::vector<double> list(const tinyxml2::XMLElement* e, const std::string& file);
double number(const tinyxml2::XMLElement* e, const std::string& file);
bool boolean(const tinyxml2::XMLElement* e, const std::string& file);
long integer(const tinyxml2::XMLElement* e, const std::string& file);

inline std::vector<double> childList(const tinyxml2::XMLElement* p, const char* name, const std::string& file)
{
    return list(child(p, name, file), file);
}
inline double childNumber(const tinyxml2::XMLElement* p, const char* name, const std::string& file)
{
    return number(child(p, name, file), file);
}

[[noreturn]] inline void fail(const tinyxml2::XMLElement* e, const std::string& file, const std::string& msg)
{
    throw InputError(file, e ? e->GetLineNum() : 0, e ? e->Name() : "", msg);
}

/// Check strictly increasing values.
void requireIncreasing(const std::vector<double>& v, const tinyxml2::XMLElement* e, const std::string& file);
/// Check every value > 0 (or >= 0 if `allowZero`).
void requirePositive(
    const std::vector<double>& v, const tinyxml2::XMLElement* e, const std::string& file, bool allowZero);
/// Check v.size() == n; `refName` names the list that sets n.
void requireLength(const std::vector<double>& v, std::size_t n, const tinyxml2::XMLElement* e, const std::string& file,
    const std::string& refName);

} // namespace simcore::crsxml
