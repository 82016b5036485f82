#include "simcore/core/atomic_file.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>

#include <climits>
#include <cstdlib>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace simcore {

AtomicFile::AtomicFile(std::string path) : mPath(std::move(path))
{
    struct stat st {};
    std::string target = mPath;
    if (::stat(mPath.c_str(), &st) == 0) {
        if (!S_ISREG(st.st_mode)) {
            // A device or pipe: there is nothing to keep intact, and a rename
            // would put a regular file in its place.
            mDirect = true;
            mOut.open(mPath, std::ios::out | std::ios::binary);
            if (!mOut.is_open())
                throw std::runtime_error(mPath + ": cannot open for writing: " + std::strerror(errno));
            return;
        }
        char real[PATH_MAX];
        if (::realpath(mPath.c_str(), real))
            target = real;
    }
    mPath = target;
    mTmp = mPath + ".tmp-" + std::to_string(::getpid());
    mOut.open(mTmp, std::ios::out | std::ios::trunc | std::ios::binary);
    if (!mOut.is_open())
        throw std::runtime_error(mPath + ": cannot open for writing: " + std::strerror(errno));
}

AtomicFile::~AtomicFile()
{
    if (!mDone)
        discard();
}

void AtomicFile::discard()
{
    if (mOut.is_open())
        mOut.close();
    if (!mDirect)
        std::remove(mTmp.c_str());
    mDone = true;
}

void AtomicFile::commit()
{
    if (mDone)
        return;
    mOut.flush();
    const bool ok = static_cast<bool>(mOut);
    mOut.close();
    if (mDirect) {
        mDone = true;
        if (!ok)
            throw std::runtime_error(mPath + ": write failed");
        return;
    }
    if (!ok) {
        discard();
        throw std::runtime_error(mPath + ": write failed (disk full or read-only?)");
    }
    // fsync the data before the rename so that a crash cannot leave an empty
    // file under the final name.
    int fd = ::open(mTmp.c_str(), O_RDONLY);
    if (fd >= 0) {
        ::fsync(fd);
        ::close(fd);
    }
    if (std::rename(mTmp.c_str(), mPath.c_str()) != 0) {
        const std::string err = std::strerror(errno);
        discard();
        throw std::runtime_error(mPath + ": cannot replace file: " + err);
    }
    mDone = true;
}

void writeFileAtomic(const std::string& path, const std::string& content)
{
    AtomicFile f(path);
    f.stream().write(content.data(), static_cast<std::streamsize>(content.size()));
    f.commit();
}

} // namespace simcore
