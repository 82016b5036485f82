#include "mpi_session.h"

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <stdexcept>

#if defined(ROCKETSIM_HAVE_MPI)
#include <mpi.h>
#endif

namespace cli {

bool launchedByMpi()
{
    for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK", "PMI_SIZE"})
        if (const char* s = std::getenv(v); s && *s)
            return true;
    return false;
}

std::size_t MpiSession::chunkBytes()
{
    // Each message at most this many bytes, far below MPI's int count limit.
    static const std::size_t bytes = [] {
        if (const char* v = std::getenv("ROCKETSIM_MPI_CHUNK_BYTES"); v && *v) {
            const long long n = std::atoll(v);
            if (n >= 1 && n <= (1LL << 30))
                return static_cast<std::size_t>(n);
        }
        return std::size_t(16) << 20;
    }();
    return bytes;
}

MpiSession& MpiSession::instance()
{
    static MpiSession session;
    return session;
}

MpiSession::MpiSession()
{
#if defined(ROCKETSIM_HAVE_MPI)
    if (!launchedByMpi())
        return;
    int provided = 0;
    if (MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided) != MPI_SUCCESS)
        throw std::runtime_error("MPI_Init_thread failed");
    MPI_Comm_rank(MPI_COMM_WORLD, &mRank);
    MPI_Comm_size(MPI_COMM_WORLD, &mSize);
    // Errors come back as return codes, reported with the rank concerned,
    // instead of the default abort without a word about our runs.
    MPI_Comm_set_errhandler(MPI_COMM_WORLD, MPI_ERRORS_RETURN);
    mActive = true;
#endif
}

MpiSession::~MpiSession()
{
    if (mAbortCode != 0)
        abort(mAbortCode);
    finalize();
}

void MpiSession::finalize()
{
#if defined(ROCKETSIM_HAVE_MPI)
    if (mActive && !mFinalized) {
        mFinalized = true;
        int finalized = 0;
        MPI_Finalized(&finalized);
        if (!finalized)
            MPI_Finalize();
    }
#endif
}

#if defined(ROCKETSIM_HAVE_MPI)
namespace {
// Each message is at most this many bytes, far below MPI's int count limit.

void check(int rc, const char* what, int peer)
{
    if (rc == MPI_SUCCESS)
        return;
    char msg[MPI_MAX_ERROR_STRING];
    int len = 0;
    MPI_Error_string(rc, msg, &len);
    throw std::runtime_error(std::string(what) + " (peer rank " + std::to_string(peer) +
        "): " + std::string(msg, static_cast<std::size_t>(len)));
}
} // namespace
#endif

void MpiSession::send(int dest, int tag, std::string_view data)
{
#if defined(ROCKETSIM_HAVE_MPI)
    if (!mActive || mFinalized)
        throw std::logic_error("MpiSession::send without an active MPI session");
    // A length message first, then the chunks, all on the same tag: MPI
    // keeps messages between two ranks with one tag in order.
    std::uint64_t n = data.size();
    check(MPI_Send(&n, 1, MPI_UINT64_T, dest, tag, MPI_COMM_WORLD), "MPI_Send", dest);
    const std::size_t chunk = chunkBytes();
    for (std::size_t off = 0; off < data.size(); off += chunk) {
        const std::size_t len = std::min(chunk, data.size() - off);
        check(
            MPI_Send(data.data() + off, static_cast<int>(len), MPI_BYTE, dest, tag, MPI_COMM_WORLD), "MPI_Send", dest);
    }
#else
    (void)dest;
    (void)tag;
    (void)data;
    throw std::logic_error("MpiSession::send: built without MPI");
#endif
}

std::string MpiSession::receive(int source, int tag)
{
#if defined(ROCKETSIM_HAVE_MPI)
    if (!mActive || mFinalized)
        throw std::logic_error("MpiSession::receive without an active MPI session");
    std::uint64_t n = 0;
    check(MPI_Recv(&n, 1, MPI_UINT64_T, source, tag, MPI_COMM_WORLD, MPI_STATUS_IGNORE), "MPI_Recv", source);
    std::string data(static_cast<std::size_t>(n), '\0');
    // Accept whatever chunk size the sender used: each receive may take up
    // to the rest of the blob (capped at 1 GiB, the largest chunk a sender
    // uses) and MPI says how much came.
    for (std::size_t off = 0; off < data.size();) {
        const std::size_t room = std::min<std::size_t>(data.size() - off, std::size_t(1) << 30);
        MPI_Status status;
        check(MPI_Recv(data.data() + off, static_cast<int>(room), MPI_BYTE, source, tag, MPI_COMM_WORLD, &status),
            "MPI_Recv", source);
        int got = 0;
        MPI_Get_count(&status, MPI_BYTE, &got);
        if (got <= 0)
            throw std::runtime_error("MPI_Recv (peer rank " + std::to_string(source) + "): empty chunk inside a " +
                std::to_string(n) + "-byte message");
        off += static_cast<std::size_t>(got);
    }
    return data;
#else
    (void)source;
    (void)tag;
    throw std::logic_error("MpiSession::receive: built without MPI");
#endif
}

void MpiSession::barrier()
{
#if defined(ROCKETSIM_HAVE_MPI)
    if (mActive && !mFinalized)
        check(MPI_Barrier(MPI_COMM_WORLD), "MPI_Barrier", -1);
#endif
}

void MpiSession::abort(int code)
{
    std::fflush(stdout);
    std::fflush(stderr);
#if defined(ROCKETSIM_HAVE_MPI)
    if (mActive && !mFinalized)
        MPI_Abort(MPI_COMM_WORLD, code);
#endif
    std::_Exit(code);
}

} // namespace cli
