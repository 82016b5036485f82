#pragma once
// Atomic file output: data goes to a temporary file beside the target and
// is renamed over it only on commit(), so a failed or interrupted write
// never leaves a partial file (and never destroys the previous one).
// A target that exists and is not a regular file (/dev/null, /dev/stdout,
// a FIFO) is written directly: renaming over it would replace the device.
// A symbolic link is followed, so the file it points to is replaced.
#include <fstream>
#include <string>

namespace simcore {

class AtomicFile {
public:
    explicit AtomicFile(std::string path);
    ~AtomicFile(); ///< discards (removes the temporary) unless committed
    AtomicFile(const AtomicFile&) = delete;
    AtomicFile& operator=(const AtomicFile&) = delete;

    bool isOpen() const { return mOut.is_open(); }
    std::ostream& stream() { return mOut; }
    /// Flush, fsync and rename over the target. Throws std::runtime_error
    /// naming the file on failure.
    void commit();
    void discard();
    const std::string& path() const { return mPath; }

private:
    std::string mPath, mTmp;
    std::ofstream mOut;
    bool mDone = false;
    bool mDirect = false; ///< special file: written in place, no rename
};

/// Write `content` to `path` atomically; throws std::runtime_error on failure.
void writeFileAtomic(const std::string& path, const std::string& content);

} // namespace simcore
