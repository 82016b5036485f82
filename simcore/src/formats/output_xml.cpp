// SimulationOutput.xml: streaming writer and reader.
#include "simcore/formats/output_xml.h"

#include <algorithm>
#include <charconv>

#include "crs_xml_util.h"
#include "simcore/core/sniff.h"
#include "simcore/core/xml_escape.h"
#include "simcore/formats/csv.h"

namespace simcore {

using tinyxml2::XMLElement;
using namespace crsxml;

namespace {

constexpr std::size_t kFlushBytes = 1 << 20;

void num(std::string& s, double v)
{
    char buf[48];
    auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, 10);
    s.append(buf, r.ptr);
}

template <class F> void listEl(std::string& s, const char* name, std::size_t n, F value)
{
    s += '<';
    s += name;
    s += '>';
    for (std::size_t i = 0; i < n; ++i) {
        if (i)
            s += ", ";
        num(s, value(i));
    }
    s += ";</";
    s += name;
    s += '>';
}

// Rows of a table, e.g. Position "e...;\nn...;\nz...;".
template <class F> void tableEl(std::string& s, const char* name, int rows, std::size_t n, F value)
{
    s += '<';
    s += name;
    s += '>';
    for (int r = 0; r < rows; ++r) {
        if (r)
            s += '\n';
        for (std::size_t i = 0; i < n; ++i) {
            if (i)
                s += ", ";
            num(s, value(r, i));
        }
        s += ';';
    }
    s += "</";
    s += name;
    s += '>';
}

bool isPhaseEvent(EventKind k)
{
    return k == EventKind::Separation || k == EventKind::Apogee || k == EventKind::Deployment;
}

} // namespace

SimulationOutputWriter::SimulationOutputWriter(const std::string& path, OutputXmlOptions opt)
    : mFile(std::make_unique<AtomicFile>(path)), mOpt(std::move(opt))
{
}

SimulationOutputWriter::~SimulationOutputWriter() = default;

void SimulationOutputWriter::flushBuffer(bool force)
{
    if (force || mBuffer.size() > kFlushBytes) {
        mFile->stream().write(mBuffer.data(), static_cast<std::streamsize>(mBuffer.size()));
        mBuffer.clear();
    }
}

void SimulationOutputWriter::begin()
{
    if (mBegun)
        return;
    mBegun = true;
    mBuffer += "<?xml version=\"1.0\" encoding=\"utf-8\"?>\n<SimulationOutput><Version>Rocketry Simulator "
               "(Cambridge Rocketry Simulator v3 format)</Version><Time>";
    mBuffer += xmlEscape(mOpt.timeStamp);
    mBuffer += "</Time><Function>";
    mBuffer += xmlEscape(mOpt.function);
    mBuffer += "</Function><Runs>\n";
}

void SimulationOutputWriter::addRun(int runId, const FlightResult& r)
{
    begin();
    std::string& s = mBuffer;
    const Eigen::Vector3d off(mOpt.siteEast, mOpt.siteNorth, 0.0);
    s += "<Run><Number>";
    s += std::to_string(runId + 1);
    s += "</Number>";
    if (r.status != FlightStatus::Ok) {
        s += "<Status>";
        s += r.status == FlightStatus::Failed ? "failed" : "cancelled";
        s += "</Status><FailureReason>";
        s += xmlEscape(r.failureReason);
        s += "</FailureReason>";
    }
    for (std::size_t bi = 0; bi < r.bodies.size(); ++bi) {
        const BodyResult& b = r.bodies[bi];
        if (bi > 0) {
            s += "\n<Body><Name>";
            s += xmlEscape(b.name);
            s += "</Name>";
        }
        // Stats: apogee and landing positions, phase-change times then landing.
        Eigen::Vector3d apo = b.apogeePosition + off;
        Eigen::Vector3d land = b.landingPosition + off;
        double landTime = b.landingTime;
        if (!b.landed && !b.samples.empty()) {
            land = b.samples.back().position + off;
            landTime = b.samples.back().time;
        }
        std::vector<double> events;
        for (const FlightEvent& e : r.events)
            if (e.body == static_cast<int>(bi) && isPhaseEvent(e.kind))
                events.push_back(e.time);
        std::sort(events.begin(), events.end());
        events.push_back(landTime);
        s += "<FlightStats>";
        listEl(s, "Apogee", 3, [&](std::size_t i) { return apo[static_cast<long>(i)]; });
        listEl(s, "Landing", 3, [&](std::size_t i) { return land[static_cast<long>(i)]; });
        listEl(s, "Events", events.size(), [&](std::size_t i) { return events[i]; });
        s += "<AscentTime>";
        num(s, b.apogeeTime);
        s += "</AscentTime></FlightStats>\n<FlightData>";
        const auto& sm = b.samples;
        const std::size_t n = sm.size();
        listEl(s, "Time", n, [&](std::size_t i) { return sm[i].time; });
        s += '\n';
        tableEl(s, "Position", 3, n, [&](int r3, std::size_t i) { return sm[i].position[r3] + off[r3]; });
        s += '\n';
        listEl(s, "Phase", n, [&](std::size_t i) { return static_cast<double>(sm[i].phase); });
        if (mOpt.longForm) {
            s += '\n';
            tableEl(s, "Velocity", 3, n, [&](int k, std::size_t i) { return sm[i].velocity[k]; });
            s += '\n';
            tableEl(s, "Attitude", 4, n, [&](int k, std::size_t i) {
                const auto& q = sm[i].attitude;
                return k == 0 ? q.w() : k == 1 ? q.x() : k == 2 ? q.y() : q.z();
            });
            s += '\n';
            tableEl(s, "AngularVelocity", 3, n, [&](int k, std::size_t i) { return sm[i].omega[k]; });
            s += '\n';
            tableEl(s, "Acceleration", 3, n, [&](int k, std::size_t i) { return sm[i].acceleration[k]; });
            s += '\n';
            listEl(s, "Thrust", n, [&](std::size_t i) { return sm[i].thrust; });
            listEl(s, "Drag", n, [&](std::size_t i) { return sm[i].drag; });
            listEl(s, "NormalForce", n, [&](std::size_t i) { return sm[i].normalForce; });
            listEl(s, "Mass", n, [&](std::size_t i) { return sm[i].mass; });
            listEl(s, "Mach", n, [&](std::size_t i) { return sm[i].mach; });
            listEl(s, "AngleOfAttack", n, [&](std::size_t i) { return sm[i].angleOfAttack; });
        }
        s += "</FlightData>";
        if (bi > 0)
            s += "</Body>";
        flushBuffer(false);
    }
    s += "</Run>\n";
    flushBuffer(false);
}

void SimulationOutputWriter::finish()
{
    begin();
    mBuffer += "</Runs></SimulationOutput>\n";
    flushBuffer(true);
    mFile->commit();
}

// ---------------------------------------------------------------- reader

namespace {

OutputBody readBody(const XMLElement* holder, const std::string& file)
{
    OutputBody b;
    const XMLElement* fs = child(holder, "FlightStats", file);
    auto vec3 = [&](const char* name) {
        const XMLElement* e = child(fs, name, file);
        const auto v = list(e, file);
        if (v.size() != 3)
            fail(e, file, "expected three values (east, north, altitude), got " + std::to_string(v.size()));
        return Eigen::Vector3d(v[0], v[1], v[2]);
    };
    b.apogee = vec3("Apogee");
    b.landing = vec3("Landing");
    b.events = childList(fs, "Events", file);
    b.ascentTime = childNumber(fs, "AscentTime", file);
    const XMLElement* fd = child(holder, "FlightData", file);
    b.time = childList(fd, "Time", file);
    const XMLElement* posEl = child(fd, "Position", file);
    std::vector<int> rowLines;
    const auto rows = parseNumberTable(text(posEl), source(posEl, file), &rowLines);
    if (rows.size() != 3)
        fail(posEl, file, "expected three rows (east; north; altitude;), got " + std::to_string(rows.size()));
    for (int r = 0; r < 3; ++r)
        if (rows[static_cast<std::size_t>(r)].size() != b.time.size())
            throw InputError(file, rowLines[static_cast<std::size_t>(r)], "Position",
                "row " + std::to_string(r + 1) + " has " + std::to_string(rows[static_cast<std::size_t>(r)].size()) +
                    " values but <Time> has " + std::to_string(b.time.size()));
    b.position.resize(b.time.size());
    for (std::size_t i = 0; i < b.time.size(); ++i)
        b.position[i] = Eigen::Vector3d(rows[0][i], rows[1][i], rows[2][i]);
    if (const XMLElement* ph = optionalChild(fd, "Phase")) {
        const auto v = list(ph, file);
        requireLength(v, b.time.size(), ph, file, "Time");
        for (double x : v) {
            if (x < 0.0 || x > 1e6 || x != static_cast<double>(static_cast<int>(x)))
                fail(ph, file, "phases must be non-negative integers, got " + formatNumber(x));
            b.phase.push_back(static_cast<int>(x));
        }
    } else {
        // The original writes no phases: each event before the landing
        // starts a new one.
        for (double t : b.time) {
            int ph = 0;
            for (std::size_t k = 0; k + 1 < b.events.size(); ++k)
                if (t > b.events[k])
                    ++ph;
            b.phase.push_back(ph);
        }
    }
    return b;
}

} // namespace

SimulationOutput parseSimulationOutput(const std::string& xmlText, const std::string& file)
{
    tinyxml2::XMLDocument doc;
    parse(doc, xmlText, file);
    const XMLElement* r = root(doc, "SimulationOutput", file);
    SimulationOutput out;
    if (const XMLElement* e = optionalChild(r, "Version"))
        out.version = text(e);
    if (const XMLElement* e = optionalChild(r, "Time"))
        out.time = text(e);
    if (const XMLElement* e = optionalChild(r, "Function"))
        out.function = text(e);
    const XMLElement* runs = child(r, "Runs", file);
    for (const XMLElement* run = runs->FirstChildElement("Run"); run; run = run->NextSiblingElement("Run")) {
        OutputRun o;
        o.number = static_cast<int>(integer(child(run, "Number", file), file));
        if (optionalChild(run, "FlightStats"))
            o.bodies.push_back(readBody(run, file));
        for (const XMLElement* b = run->FirstChildElement("Body"); b; b = b->NextSiblingElement("Body")) {
            OutputBody ob = readBody(b, file);
            ob.name = text(child(b, "Name", file));
            o.bodies.push_back(std::move(ob));
        }
        out.runs.push_back(std::move(o));
    }
    return out;
}

SimulationOutput readSimulationOutput(const std::string& path) { return parseSimulationOutput(readFile(path), path); }

TrackSet tracksFromOutput(const SimulationOutput& out, const std::string& mainName)
{
    TrackSet ts;
    for (const OutputRun& r : out.runs) {
        for (const OutputBody& b : r.bodies) {
            Track t;
            t.run = r.number - 1;
            t.stage = b.name.empty() ? mainName : b.name;
            double d = 0.0;
            for (std::size_t i = 0; i < b.time.size(); ++i) {
                if (i > 0)
                    d += (b.position[i] - b.position[i - 1]).norm();
                TrackPoint p;
                p.time = b.time[i];
                p.east = b.position[i].x();
                p.north = b.position[i].y();
                p.altitude = b.position[i].z();
                p.distance = d;
                p.phase = i < b.phase.size() ? b.phase[i] : 0;
                t.points.push_back(p);
            }
            ts.tracks.push_back(std::move(t));
        }
    }
    return ts;
}

TrackSet readTrackFile(const std::string& path)
{
    const std::string text = readFile(path);
    if (looksLikeXml(text))
        return tracksFromOutput(parseSimulationOutput(text, path));
    return parseTrajectoryCsv(text, path);
}

} // namespace simcore
