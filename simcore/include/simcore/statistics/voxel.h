#pragma once
// Voxel grids of sigma tubes and the paper's scenario comparison (Table 5).
// Cells are cubes of edge `block` on a grid anchored at the origin of the
// coordinates (cell (i, j, k) spans [i b, (i+1) b) etc.), so two scenarios
// flown from the same site share the grid. A cell belongs to a tube when its
// centre is inside.
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "simcore/core/json.h"
#include "simcore/statistics/statistics.h"

namespace simcore {

class VoxelSet {
public:
    VoxelSet() = default;
    explicit VoxelSet(double block) : mBlock(block) {}

    double block() const { return mBlock; }
    std::size_t size() const { return mKeys.size(); }
    bool empty() const { return mKeys.empty(); }
    bool contains(int i, int j, int k) const;
    /// Sorted packed keys (21 bits per index, offset 2^20).
    const std::vector<std::uint64_t>& keys() const { return mKeys; }
    /// Centre of a packed cell.
    Eigen::Vector3d centre(std::uint64_t key) const;
    double volume() const { return static_cast<double>(mKeys.size()) * mBlock * mBlock * mBlock; }

    static std::uint64_t pack(int i, int j, int k);
    static void unpack(std::uint64_t key, int& i, int& j, int& k);
    /// Build from unsorted keys (sorted and de-duplicated here).
    static VoxelSet fromKeys(double block, std::vector<std::uint64_t> keys);

private:
    double mBlock = 1.0;
    std::vector<std::uint64_t> mKeys;
};

/// Cells whose centre is inside the tube. Throws std::invalid_argument if
/// the block is not positive or the grid would exceed `maxCells` candidates.
VoxelSet voxelizeTube(const SigmaTube& tube, double block, std::size_t maxCells = 400'000'000);

struct VoxelComparison {
    double block = 0.0;
    long first = 0, second = 0; ///< cells of scenario A / B
    long added = 0, removed = 0, unchanged = 0;
    double addedPct = 0.0, removedPct = 0.0, unchangedPct = 0.0; ///< of A's cells; removed + unchanged = 100
};
VoxelComparison compareVoxels(const VoxelSet& a, const VoxelSet& b);

/// Table 5: the k-sigma tubes of A and B voxelised at each block size.
std::vector<VoxelComparison> compareScenarios(const TrajectoryStatistics& a, const TrajectoryStatistics& b,
    double k = 1.0, const std::vector<double>& blocks = {100, 50, 20},
    TubeMembership membership = TubeMembership::Swept);

/// {"blocks": {"100": {"added_pct", "removed_pct", "unchanged_pct",
/// "first_cells", "second_cells", "added", "removed", "unchanged"}, ...}}
/// keyed by the block size written as a number ("100", "2.5").
Json comparisonJson(const std::vector<VoxelComparison>& rows);

} // namespace simcore
