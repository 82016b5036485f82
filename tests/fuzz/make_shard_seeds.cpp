// Writes the seed inputs of fuzz_shard and fuzz_json (a small valid shard
// file, its record blob, its JSON header) into the directory given. Built
// and run by scripts/fuzz.sh; not a fuzz target (no fuzz_ prefix).
#include <fstream>
#include <iostream>

#include "simcore/formats/shard_io.h"

using namespace simcore;

int main(int argc, char** argv)
{
    if (argc != 2) {
        std::cerr << "usage: make_shard_seeds DIR\n";
        return 2;
    }
    const std::string dir = argv[1];
    std::vector<RunRecord> records(3);
    for (int i = 0; i < 3; ++i) {
        RunRecord& r = records[static_cast<std::size_t>(i)];
        r.run = i;
        r.summary.apogee = 1000.0 + i;
        r.summary.landingEast = 10.0 * i;
        FlightEvent e{EventKind::Apogee, 12.0 + i};
        r.events.push_back(e);
        Track t;
        t.run = i;
        t.stage = "SingleStage";
        t.points.resize(2);
        r.tracks.push_back(t);
    }
    records[2].status = FlightStatus::Failed;
    records[2].failureReason = "no landing before the maximum time of 60 s";
    ShardHeader h;
    h.inputDigest = h.caseDigest = h.uncertaintyDigest = h.optionsDigest = "0123456789abcdef";
    h.runs = 6;
    h.shardCount = 2;
    h.shardIndex = 1;
    h.runBegin = 0;
    h.runEnd = 3;
    h.completed = 2;
    h.failed = 1;
    h.context = Json::object();
    h.context["input"] = Json(std::string("SimulationInput.xml"));
    writeShardFile(dir + "/seed.shard", h, records);
    std::ofstream(dir + "/records.bin", std::ios::binary) << serialiseRunRecords(records);
    std::ofstream(dir + "/header.json", std::ios::binary) << h.toJson().dump(2);
    return 0;
}
