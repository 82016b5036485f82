#include "simcore/statistics/voxel.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace simcore {

namespace {
constexpr int kBits = 21;
constexpr std::int64_t kOffset = 1 << (kBits - 1);
constexpr std::uint64_t kMask = (1ULL << kBits) - 1;
} // namespace

std::uint64_t VoxelSet::pack(int i, int j, int k)
{
    auto f = [](int v) {
        const std::int64_t o = static_cast<std::int64_t>(v) + kOffset;
        if (o < 0 || o > static_cast<std::int64_t>(kMask))
            throw std::out_of_range("voxel index out of range: " + std::to_string(v));
        return static_cast<std::uint64_t>(o);
    };
    return (f(i) << (2 * kBits)) | (f(j) << kBits) | f(k);
}

void VoxelSet::unpack(std::uint64_t key, int& i, int& j, int& k)
{
    i = static_cast<int>(static_cast<std::int64_t>((key >> (2 * kBits)) & kMask) - kOffset);
    j = static_cast<int>(static_cast<std::int64_t>((key >> kBits) & kMask) - kOffset);
    k = static_cast<int>(static_cast<std::int64_t>(key & kMask) - kOffset);
}

VoxelSet VoxelSet::fromKeys(double block, std::vector<std::uint64_t> keys)
{
    VoxelSet v(block);
    std::sort(keys.begin(), keys.end());
    keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
    v.mKeys = std::move(keys);
    return v;
}

bool VoxelSet::contains(int i, int j, int k) const
{
    return std::binary_search(mKeys.begin(), mKeys.end(), pack(i, j, k));
}

Eigen::Vector3d VoxelSet::centre(std::uint64_t key) const
{
    int i, j, k;
    unpack(key, i, j, k);
    return {(i + 0.5) * mBlock, (j + 0.5) * mBlock, (k + 0.5) * mBlock};
}

VoxelSet voxelizeTube(const SigmaTube& tube, double block, std::size_t maxCells)
{
    if (!(block > 0.0) || !std::isfinite(block))
        throw std::invalid_argument("voxel block size must be positive");
    // Each segment tests only the cells of its own bounding box; the union
    // is taken by sorting the keys.
    std::size_t candidates = 0;
    for (int s = 0; s < tube.segments(); ++s) {
        Eigen::Vector3d lo, hi;
        tube.segmentBounds(s, lo, hi);
        std::size_t c = 1;
        for (int a = 0; a < 3; ++a)
            c *= static_cast<std::size_t>(
                std::max(0.0, std::floor(hi[a] / block - 0.5) - std::ceil(lo[a] / block - 0.5) + 1));
        candidates += c;
    }
    if (candidates > maxCells)
        throw std::invalid_argument("voxel grid too fine: " + std::to_string(candidates) +
            " candidate cells at block " + std::to_string(block) + " m");
    std::vector<std::uint64_t> keys;
    for (int s = 0; s < tube.segments(); ++s) {
        Eigen::Vector3d lo, hi;
        tube.segmentBounds(s, lo, hi);
        // Cells whose centre (i + 0.5) b lies in [lo, hi].
        const int i0 = static_cast<int>(std::ceil(lo.x() / block - 0.5)),
                  i1 = static_cast<int>(std::floor(hi.x() / block - 0.5));
        const int j0 = static_cast<int>(std::ceil(lo.y() / block - 0.5)),
                  j1 = static_cast<int>(std::floor(hi.y() / block - 0.5));
        const int k0 = static_cast<int>(std::ceil(lo.z() / block - 0.5)),
                  k1 = static_cast<int>(std::floor(hi.z() / block - 0.5));
        for (int i = i0; i <= i1; ++i)
            for (int j = j0; j <= j1; ++j)
                for (int k = k0; k <= k1; ++k) {
                    const Eigen::Vector3d c((i + 0.5) * block, (j + 0.5) * block, (k + 0.5) * block);
                    if (tube.segmentContains(s, c))
                        keys.push_back(VoxelSet::pack(i, j, k));
                }
    }
    return VoxelSet::fromKeys(block, std::move(keys));
}

VoxelComparison compareVoxels(const VoxelSet& a, const VoxelSet& b)
{
    VoxelComparison c;
    c.block = a.block();
    c.first = static_cast<long>(a.size());
    c.second = static_cast<long>(b.size());
    const auto& ka = a.keys();
    const auto& kb = b.keys();
    std::size_t i = 0, j = 0;
    while (i < ka.size() && j < kb.size()) {
        if (ka[i] == kb[j]) {
            ++c.unchanged;
            ++i;
            ++j;
        } else if (ka[i] < kb[j]) {
            ++c.removed;
            ++i;
        } else {
            ++c.added;
            ++j;
        }
    }
    c.removed += static_cast<long>(ka.size() - i);
    c.added += static_cast<long>(kb.size() - j);
    if (c.first > 0) {
        c.addedPct = 100.0 * c.added / c.first;
        c.removedPct = 100.0 * c.removed / c.first;
        c.unchangedPct = 100.0 * c.unchanged / c.first;
    }
    return c;
}

std::vector<VoxelComparison> compareScenarios(const TrajectoryStatistics& a, const TrajectoryStatistics& b, double k,
    const std::vector<double>& blocks, TubeMembership membership)
{
    const SigmaTube ta(a, k, membership), tb(b, k, membership);
    std::vector<VoxelComparison> out;
    for (double bl : blocks)
        out.push_back(compareVoxels(voxelizeTube(ta, bl), voxelizeTube(tb, bl)));
    return out;
}

} // namespace simcore
