#pragma once
// Failing file systems for save-safety tests, without mount rights and also
// as root (CI runs the suite as root in a container that cannot mount):
//
// - ReadOnlyDirectory: the code runs in a forked child that, when it is
//   root, first drops to the unprivileged uid/gid 65534 ("nobody"); the
//   caller makes the target's directory read-only (0555), which root would
//   ignore but nobody cannot.
// - DiskFull: the child's RLIMIT_FSIZE is a few kB with SIGXFSZ ignored, so
//   writes past it fail with EFBIG exactly where a full disk fails them
//   with ENOSPC. The limit binds root too.
//
// The child reports how the code ended through its exit status; the parent
// checks the files afterwards. Either way the test never skips.
//
// - ActAsNobody: the same read-only directory without a fork, by changing
//   only the effective ids for a moment (for the desktop program's tests).
#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <exception>
#include <functional>
#include <grp.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

namespace testsupport {

enum class WriteFailure { ReadOnlyDirectory, DiskFull };

/// How the code ended in the child.
enum class ChildOutcome { Threw, Returned, SetupFailed, Crashed };

constexpr unsigned kNobody = 65534;

/// Puts the calling process under `how` (call it in a child only: it cannot
/// be undone). False if the privileges could not be dropped.
inline bool applyWriteFailure(WriteFailure how, unsigned long fileSizeLimit = 4096)
{
    if (how == WriteFailure::DiskFull) {
        std::signal(SIGXFSZ, SIG_IGN);
        rlimit l{};
        if (::getrlimit(RLIMIT_FSIZE, &l) != 0)
            return false;
        l.rlim_cur = fileSizeLimit;
        return ::setrlimit(RLIMIT_FSIZE, &l) == 0;
    }
    if (::geteuid() != 0)
        return true; // an ordinary user already respects 0555
    // Groups first, then gid, then uid (after setuid the others are denied).
    return ::setgroups(0, nullptr) == 0 && ::setgid(kNobody) == 0 && ::setuid(kNobody) == 0 && ::geteuid() != 0;
}

/// Runs `code` in a forked child under `how`; `code` should attempt the
/// save. Only async-signal-unsafe work of the test's own code runs in the
/// child (the process has no other threads doing I/O at that point).
inline ChildOutcome runWithWriteFailure(WriteFailure how, const std::function<void()>& code)
{
    const pid_t pid = ::fork();
    if (pid < 0)
        return ChildOutcome::SetupFailed;
    if (pid == 0) {
        if (!applyWriteFailure(how))
            ::_exit(2);
        try {
            code();
        } catch (const std::exception&) {
            ::_exit(0);
        }
        ::_exit(1);
    }
    int status = 0;
    while (::waitpid(pid, &status, 0) < 0)
        if (errno != EINTR)
            return ChildOutcome::SetupFailed;
    if (!WIFEXITED(status))
        return ChildOutcome::Crashed;
    switch (WEXITSTATUS(status)) {
    case 0:
        return ChildOutcome::Threw;
    case 1:
        return ChildOutcome::Returned;
    default:
        return ChildOutcome::SetupFailed;
    }
}

/// For code that cannot run in a forked child (a GUI with its display
/// connection): while this lives, a root process acts with the effective
/// uid/gid 65534, so a 0555 directory refuses it; the real and saved ids stay
/// root, and the destructor takes root back. A no-op for other users.
class ActAsNobody {
public:
    ActAsNobody() : mWasRoot(::geteuid() == 0)
    {
        if (mWasRoot)
            mOk = ::setegid(kNobody) == 0 && ::seteuid(kNobody) == 0;
    }
    ~ActAsNobody()
    {
        if (mWasRoot) {
            // uid first: only root may set the gid back.
            [[maybe_unused]] const int a = ::seteuid(0);
            [[maybe_unused]] const int b = ::setegid(0);
        }
    }
    ActAsNobody(const ActAsNobody&) = delete;
    ActAsNobody& operator=(const ActAsNobody&) = delete;
    /// False if root could not drop its effective ids.
    bool ok() const { return mOk; }

private:
    bool mWasRoot = false;
    bool mOk = true;
};

} // namespace testsupport
