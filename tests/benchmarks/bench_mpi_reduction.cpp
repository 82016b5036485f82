// The CPU cost of the reduction of an ensemble over MPI ranks or shards,
// per run: serialising a run record on a rank, reading it back on rank 0,
// and renumbering trajectory CSV rows while joining the parts. The network
// transfer is measured end to end by scripts/bench-mpi.sh.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "shard_distribution.h"
#include "simcore/ensemble/montecarlo.h"
#include "simcore/formats/shard_io.h"

namespace {

// A record as the CLI keeps it (no compact tracks: keepTracks = false) or
// as the statistics keep it (one body, 3 phases x 40 points).
simcore::RunRecord makeRecord(int run, bool tracks)
{
    simcore::RunRecord r;
    r.run = run;
    r.inputs.cd = 1.01;
    r.summary.apogee = 2400.0 + run;
    for (int i = 0; i < 8; ++i)
        r.events.push_back(
            simcore::FlightEvent{simcore::EventKind::Apogee, 1.0 * i, 0, "drogue", Eigen::Vector3d(1, 2, 3)});
    if (tracks) {
        simcore::Track t;
        t.run = run;
        t.stage = "SingleStage";
        for (int i = 0; i < 118; ++i)
            t.points.push_back(simcore::TrackPoint{0.5 * i, 1.0 * i, 2.0 * i, 3.0 * i, 4.0 * i, i / 40});
        r.tracks.push_back(t);
    }
    return r;
}

void BM_SerialiseRecords(benchmark::State& state)
{
    std::vector<simcore::RunRecord> recs;
    for (int i = 0; i < 1000; ++i)
        recs.push_back(makeRecord(i, state.range(0) != 0));
    std::size_t bytes = 0;
    for (auto _ : state) {
        const std::string blob = simcore::serialiseRunRecords(recs);
        bytes = blob.size();
        benchmark::DoNotOptimize(blob.data());
    }
    state.SetItemsProcessed(state.iterations() * 1000);
    state.counters["bytes_per_run"] = static_cast<double>(bytes) / 1000.0;
}
BENCHMARK(BM_SerialiseRecords)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

void BM_DeserialiseRecords(benchmark::State& state)
{
    std::vector<simcore::RunRecord> recs;
    for (int i = 0; i < 1000; ++i)
        recs.push_back(makeRecord(i, state.range(0) != 0));
    const std::string blob = simcore::serialiseRunRecords(recs);
    for (auto _ : state) {
        auto back = simcore::deserialiseRunRecords(blob, "bench");
        benchmark::DoNotOptimize(back.data());
    }
    state.SetItemsProcessed(state.iterations() * 1000);
}
BENCHMARK(BM_DeserialiseRecords)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

void BM_CsvJoinRows(benchmark::State& state)
{
    // Rows like the trajectory CSV's (about 70 bytes each).
    std::string chunk;
    for (int i = 0; i < 10000; ++i)
        chunk += std::to_string(i) + ",17,SingleStage,12.3456789,123.456789,-234.567891,1234.56789,1456.7891,1\n";
    const std::string path = (std::filesystem::temp_directory_path() / "bench-mpi-join.csv").string();
    for (auto _ : state) {
        cli::CsvJoiner j(path, "INDEX,ID_STR");
        for (int k = 0; k < 10; ++k) {
            j.addChunk(chunk);
            j.endPart();
        }
        j.finish();
    }
    std::remove(path.c_str());
    state.SetItemsProcessed(state.iterations() * 100000);
    state.SetBytesProcessed(state.iterations() * 10 * static_cast<long long>(chunk.size()));
}
BENCHMARK(BM_CsvJoinRows)->Unit(benchmark::kMillisecond);

} // namespace

BENCHMARK_MAIN();
