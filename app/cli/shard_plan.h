#pragma once
// How an ensemble of N runs is cut into M contiguous slices (MPI ranks or
// shard files), and the parsing of '--shard K/M'. Slice k (0-based) is
// [floor(N k / M), floor(N (k+1) / M)): sizes differ by at most one, and the
// slices tile [0, N) in order. Every run keeps its own seed from (master
// seed, run index), so the cut never changes a run.
#include <string>

namespace cli {

struct RunSlice {
    long begin = 0, end = 0; ///< runs [begin, end)
    long size() const { return end - begin; }
};

/// Slice `index` (0-based, < parts) of `runs` runs cut into `parts`.
RunSlice sliceOf(long runs, int parts, int index);

/// "runs 4..7" (inclusive, as users count), or "no runs" for an empty slice.
std::string describeSlice(const RunSlice& s);

struct ShardSpec {
    int index = 1; ///< K, 1-based
    int count = 1; ///< M
};

/// Parse "K/M" (1 <= K <= M), or "slurm" / "slurm/M": K from
/// SLURM_ARRAY_TASK_ID relative to SLURM_ARRAY_TASK_MIN (so --array=0-9 and
/// --array=1-10 both work), M from SLURM_ARRAY_TASK_COUNT unless given.
/// Throws UsageError naming --shard.
ShardSpec parseShardSpec(const std::string& text);

} // namespace cli
