#include "viz/statistics_adapter.h"

#include <algorithm>
#include <iterator>

namespace viz {

SigmaTubeData tubeData(const simcore::TrajectoryStatistics& st, double k)
{
    return SigmaTubeData{st.mean, st.covariance, k};
}

ComparisonBlocks comparisonBlocks(const simcore::VoxelSet& a, const simcore::VoxelSet& b)
{
    ComparisonBlocks out;
    out.blockSize = a.block();
    const auto& ka = a.keys();
    const auto& kb = b.keys();
    // Both key lists are sorted: set operations in one pass each.
    std::vector<std::uint64_t> added, removed, both;
    std::set_difference(kb.begin(), kb.end(), ka.begin(), ka.end(), std::back_inserter(added));
    std::set_difference(ka.begin(), ka.end(), kb.begin(), kb.end(), std::back_inserter(removed));
    std::set_intersection(ka.begin(), ka.end(), kb.begin(), kb.end(), std::back_inserter(both));
    for (auto key : added)
        out.added.push_back(a.centre(key));
    for (auto key : removed)
        out.removed.push_back(a.centre(key));
    for (auto key : both)
        out.unchanged.push_back(a.centre(key));
    return out;
}

} // namespace viz
