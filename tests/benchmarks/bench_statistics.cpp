// Trajectory statistics of a 10,000-track ensemble: the original's 100-run
// export (about 470 points per track) replicated with offsets that grow
// along the flight, so the sizes are those of a real 10,000-run export.
//   bench_statistics
#include <benchmark/benchmark.h>

#include "simcore/formats/csv.h"
#include "simcore/core/rng.h"
#include "simcore/statistics/statistics.h"
#include "simcore/statistics/voxel.h"

using namespace simcore;

namespace {

const TrackSet& bigEnsemble()
{
    static const TrackSet set = [] {
        const TrackSet base = readTrajectoryCsv(ROCKETSIM_TEST_DATA_DIR "/crs/rocket_trajectories.csv");
        TrackSet s;
        Rng rng(99, 0);
        for (int copy = 0; copy < 100; ++copy)
            for (const Track& t : base.tracks) {
                Track c = t;
                c.run = copy * 100 + t.run;
                const double de = copy ? 30.0 * rng.normal() : 0.0, dn = copy ? 30.0 * rng.normal() : 0.0;
                const double tEnd = std::max(1.0, t.points.back().time);
                for (TrackPoint& p : c.points) {
                    p.east += de * p.time / tEnd;
                    p.north += dn * p.time / tEnd;
                }
                s.tracks.push_back(std::move(c));
            }
        return s;
    }();
    return set;
}

void BM_AlignAndMoments10k(benchmark::State& state)
{
    const TrackSet& s = bigEnsemble();
    long points = 0;
    for (const Track& t : s.tracks)
        points += static_cast<long>(t.points.size());
    for (auto _ : state) {
        const TrajectoryStatistics st = trajectoryStatistics(s);
        benchmark::DoNotOptimize(st.mean.data());
    }
    state.counters["tracks"] = static_cast<double>(s.tracks.size());
    state.counters["points"] = static_cast<double>(points);
}
BENCHMARK(BM_AlignAndMoments10k)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_LandingAndClusters10k(benchmark::State& state)
{
    const TrackSet& s = bigEnsemble();
    const AlignedEnsemble a = alignTracks(s);
    for (auto _ : state) {
        const LandingStatistics ls = landingStatistics(landingPoints(s));
        const ClusterResult c = findClusters(a);
        benchmark::DoNotOptimize(ls.count + static_cast<long>(c.clusters.size()));
    }
}
BENCHMARK(BM_LandingAndClusters10k)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_VoxelCompare(benchmark::State& state)
{
    const TrajectoryStatistics a = trajectoryStatistics(bigEnsemble());
    TrajectoryStatistics b = a;
    for (auto& m : b.mean)
        m.x() += 100.0;
    const double block = static_cast<double>(state.range(0));
    for (auto _ : state) {
        const auto rows = compareScenarios(a, b, 1.0, {block});
        benchmark::DoNotOptimize(rows.front().unchanged);
    }
}
BENCHMARK(BM_VoxelCompare)->Arg(100)->Arg(50)->Arg(20)->Unit(benchmark::kMillisecond)->UseRealTime();

} // namespace

BENCHMARK_MAIN();
