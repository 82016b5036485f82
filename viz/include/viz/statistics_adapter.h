#pragma once
// Turning simcore's trajectory statistics into scene input (plain data).
#include "simcore/statistics/statistics.h"
#include "simcore/statistics/voxel.h"
#include "viz/scene.h"
#include "viz/sigma_tube.h"

namespace viz {

/// The k-sigma volume of a statistics result (mean and the positive
/// definite covariance blocks the ellipsoids use).
SigmaTubeData tubeData(const simcore::TrajectoryStatistics& st, double k);

/// Blocks of a comparison of scenario A (first) with B: in B only = added,
/// in A only = removed, in both = unchanged (the paper's green, red, blue).
ComparisonBlocks comparisonBlocks(const simcore::VoxelSet& a, const simcore::VoxelSet& b);

} // namespace viz
