// The weather readers and ensembles in weather.
//   BM_ReadGfsSizedGrib: a global 0.25 deg GRIB2 (1440 x 721 points, gh t u v
//     on 6 isobaric levels, 16-bit simple packing: about 50 MB, made here with
//     ecCodes once) read at one site. Target: under a second.
//   BM_EnsembleInTable / BM_EnsembleInWeather: 200 runs of the sample rocket
//     (tests/data/crs/SimulationInput.xml, paper uncertainty, 1 thread) in a
//     fixed wind table, and drawing members and launch times from the bundled
//     example weather file (5 members, 6 h window). Target: no slower per run.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <numbers>
#include <vector>

#include <eccodes.h>

#include "simcore/ensemble/montecarlo.h"
#include "simcore/formats/crs_io.h"
#include "simcore/weather/weather.h"

using namespace simcore;

namespace {

const std::string& gfsFile()
{
    static const std::string path = [] {
        const std::string p = (std::filesystem::temp_directory_path() / "rocketsim_bench_gfs_0p25.grib2").string();
        FILE* f = std::fopen(p.c_str(), "wb");
        const int ni = 1440, nj = 721;
        std::vector<double> vals(static_cast<std::size_t>(ni * nj));
        const int levels[] = {850, 700, 500, 300, 250, 200};
        const double gh[] = {1500, 3100, 5800, 9500, 10800, 12300};
        const double t[] = {285, 275, 255, 230, 222, 217};
        for (int k = 0; k < 6; ++k)
            for (const char* name : {"gh", "t", "u", "v"}) {
                codes_handle* h = codes_grib_handle_new_from_samples(nullptr, "regular_ll_pl_grib2");
                codes_set_string(h, "shortName", name, nullptr);
                codes_set_string(h, "typeOfLevel", "isobaricInhPa", nullptr);
                codes_set_long(h, "level", levels[k]);
                codes_set_long(h, "dataDate", 20240621);
                codes_set_long(h, "dataTime", 1200);
                codes_set_long(h, "Ni", ni);
                codes_set_long(h, "Nj", nj);
                codes_set_long(h, "jScansPositively", 0);
                codes_set_double(h, "latitudeOfFirstGridPointInDegrees", 90.0);
                codes_set_double(h, "latitudeOfLastGridPointInDegrees", -90.0);
                codes_set_double(h, "longitudeOfFirstGridPointInDegrees", 0.0);
                codes_set_double(h, "longitudeOfLastGridPointInDegrees", 359.75);
                codes_set_double(h, "iDirectionIncrementInDegrees", 0.25);
                codes_set_double(h, "jDirectionIncrementInDegrees", 0.25);
                codes_set_long(h, "bitsPerValue", 16);
                const std::string n = name;
                for (int j = 0; j < nj; ++j) {
                    const double lat = (90.0 - 0.25 * j) * std::numbers::pi / 180.0;
                    for (int i = 0; i < ni; ++i) {
                        const double lon = 0.25 * i * std::numbers::pi / 180.0;
                        const double w = std::cos(lat) * std::cos(3 * lon);
                        vals[static_cast<std::size_t>(j * ni + i)] = n == "gh" ? gh[k] + 80 * w
                            : n == "t"                                         ? t[k] + 20 * std::cos(lat) + 2 * w
                            : n == "u"                                         ? 10 + 15 * w
                                                                               : 5 * w;
                    }
                }
                codes_set_double_array(h, "values", vals.data(), vals.size());
                const void* buf = nullptr;
                std::size_t size = 0;
                codes_get_message(h, &buf, &size);
                std::fwrite(buf, 1, size, f);
                codes_handle_delete(h);
            }
        std::fclose(f);
        return p;
    }();
    return path;
}

void BM_ReadGfsSizedGrib(benchmark::State& state)
{
    const std::string& f = gfsFile();
    std::size_t levels = 0;
    for (auto _ : state) {
        const WeatherData d = readWeather(f, GeoSite{32.99, -106.97});
        levels = d.profiles.front().size();
        benchmark::DoNotOptimize(levels);
    }
    state.counters["file_MB"] = static_cast<double>(std::filesystem::file_size(f)) / 1e6;
    state.counters["levels"] = static_cast<double>(levels);
}
BENCHMARK(BM_ReadGfsSizedGrib)->Unit(benchmark::kMillisecond)->UseRealTime();

const WeatherData& exampleWeather()
{
    static const WeatherData d =
        readWeather(ROCKETSIM_RESOURCES_DIR "/examples/weather/spaceport_2024-06-21.grib2", GeoSite{32.99, -106.97});
    return d;
}

SimulationCase sampleCase(bool withWeather)
{
    SimulationCase sc = readSimulationInput(ROCKETSIM_TEST_DATA_DIR "/crs/SimulationInput.xml").sc;
    sc.site.altitude = 1401.0;
    const std::int64_t t0 = exampleWeather().times.front();
    applyWeather(sc, weatherProfileAt(exampleWeather(), t0, std::nullopt));
    if (withWeather) {
        auto w = std::make_shared<WeatherEnsemble>();
        w->data = exampleWeather();
        w->timeBegin = t0;
        w->timeEnd = t0 + 6 * 3600;
        sc.weatherEnsemble = w;
    }
    return sc;
}

void ensemble(benchmark::State& state, bool withWeather)
{
    const SimulationCase sc = sampleCase(withWeather);
    const UncertaintySpec u = UncertaintySpec::paperDefaults();
    EnsembleOptions o;
    o.runs = 200;
    o.threads = 1;
    o.keepTracks = false;
    long runs = 0, failed = 0;
    for (auto _ : state) {
        const EnsembleResult r = runMonteCarlo(sc, u, o);
        runs += r.completed;
        failed += r.failed;
    }
    state.counters["runs_per_s"] = benchmark::Counter(static_cast<double>(runs), benchmark::Counter::kIsRate);
    state.counters["failed"] = static_cast<double>(failed);
}

void BM_EnsembleInTable(benchmark::State& state) { ensemble(state, false); }
void BM_EnsembleInWeather(benchmark::State& state) { ensemble(state, true); }
BENCHMARK(BM_EnsembleInTable)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_EnsembleInWeather)->Unit(benchmark::kMillisecond)->UseRealTime();

} // namespace

BENCHMARK_MAIN();
