#pragma once
// The MPI side of 'run --runs N' under mpirun: detection of an MPI launch,
// initialisation on first use, and blocking transfer of byte blobs between
// ranks. Without MPI support compiled in (ROCKETSIM_HAVE_MPI), or when the
// process was not started by an MPI launcher, the session is inactive:
// rank 0 of 1, and a plain run never needs mpirun.
#include <string>
#include <string_view>

namespace cli {

/// True when the environment says an MPI launcher started this process
/// (Open MPI's OMPI_COMM_WORLD_SIZE, PMIx's PMIX_RANK, PMI/Hydra's PMI_RANK
/// or PMI_SIZE).
bool launchedByMpi();

class MpiSession {
public:
    /// The process-wide session: MPI_Init_thread (funnelled: only the main
    /// thread calls MPI) on first call when launchedByMpi(); finalised at
    /// exit.
    static MpiSession& instance();

    bool active() const { return mActive; }
    int rank() const { return mRank; }
    int size() const { return mSize; }

    /// Send / receive one blob of any size (chunked; blocking). Tags < 1000.
    /// Chunks are 16 MiB, or ROCKETSIM_MPI_CHUNK_BYTES (for tests of the
    /// chunking); the receiver takes any chunk size.
    void send(int dest, int tag, std::string_view data);
    std::string receive(int source, int tag);
    void barrier();
    /// MPI_Abort the whole job (after a message has been printed).
    [[noreturn]] void abort(int code);
    /// The chunk size in bytes (see send()).
    static std::size_t chunkBytes();
    /// At exit, MPI_Abort(code) instead of MPI_Finalize (rank 0 failed: the
    /// other ranks must not wait for it).
    void abortAtExit(int code) { mAbortCode = code; }
    /// MPI_Finalize now (idempotent); later calls to send/receive are errors.
    void finalize();

    MpiSession(const MpiSession&) = delete;
    MpiSession& operator=(const MpiSession&) = delete;

private:
    MpiSession();
    ~MpiSession();
    bool mActive = false;
    bool mFinalized = false;
    int mRank = 0;
    int mSize = 1;
    int mAbortCode = 0;
};

} // namespace cli
