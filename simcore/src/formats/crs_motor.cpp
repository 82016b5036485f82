// The original system's Motor XML (its motor library, SI units).
#include "simcore/formats/crs_io.h"

#include "crs_xml_util.h"

namespace simcore {

using tinyxml2::XMLElement;
using namespace crsxml;

MotorCurve parseMotorXml(const std::string& xmlText, const std::string& file)
{
    tinyxml2::XMLDocument doc;
    parse(doc, xmlText, file);
    const XMLElement* r = root(doc, "Motor", file);
    MotorCurve m;
    m.name = text(child(r, "Name", file));
    m.name.erase(0, m.name.find_first_not_of(" \t\r\n"));
    m.name.erase(m.name.find_last_not_of(" \t\r\n") + 1);
    if (m.name.empty())
        fail(child(r, "Name", file), file, "empty motor name");
    m.designation = m.name;
    struct F {
        const char* name;
        double* v;
        bool allowZero;
    };
    F scalars[] = {{"Length", &m.length, false}, {"Diameter", &m.diameter, false}, {"LoadedMass", &m.loadedMass, false},
        {"DryMass", &m.dryMass, true}};
    for (const F& f : scalars) {
        const XMLElement* e = child(r, f.name, file);
        *f.v = number(e, file);
        if (f.allowZero ? *f.v < 0.0 : !(*f.v > 0.0))
            fail(e, file, std::string("must be ") + (f.allowZero ? "non-negative" : "positive") + " (SI units)");
    }
    if (m.dryMass > m.loadedMass)
        fail(child(r, "DryMass", file), file, "larger than LoadedMass");
    const XMLElement* tEl = child(r, "Time", file);
    const XMLElement* fEl = child(r, "Thrust", file);
    m.time = list(tEl, file);
    m.thrust = list(fEl, file);
    if (m.time.size() < 2)
        fail(tEl, file, "a thrust curve needs at least two points");
    requireIncreasing(m.time, tEl, file);
    requireLength(m.thrust, m.time.size(), fEl, file, "Time");
    requirePositive(m.thrust, fEl, file, true);
    m.sourceFile = file;
    m.sourceLine = r->GetLineNum();
    return m;
}

MotorCurve readMotorXml(const std::string& path) { return parseMotorXml(readFile(path), path); }

} // namespace simcore
