#pragma once
// Reading OpenRocket's containers: ZIP archives through libzip (entries
// "stored" or "deflate", CRC-checked; no encryption) and gzip through zlib.
// Every error names the archive.
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

struct zip; // libzip's archive (zip_t)

namespace designer {

/// A damaged or unsupported archive; what() starts with the file's name.
class ArchiveError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

struct ZipEntry {
    std::string name;
    std::uint16_t method = 0; ///< 0 stored, 8 deflate
    std::uint32_t crc32 = 0;
    std::uint64_t compressedSize = 0;
    std::uint64_t uncompressedSize = 0;
    std::uint64_t index = 0; ///< position in the central directory
    bool encrypted = false;  ///< refused on read
};

class ZipArchive {
public:
    /// Parse the central directory of `data` (the archive's bytes, kept);
    /// `name` is used in messages. Throws ArchiveError.
    ZipArchive(std::string data, std::string name);
    ~ZipArchive();
    ZipArchive(ZipArchive&&) noexcept;
    /// Read a whole file; throws ArchiveError (also when it cannot be opened).
    static ZipArchive fromFile(const std::string& path);

    const std::vector<ZipEntry>& entries() const { return mEntries; }
    /// nullptr if absent.
    const ZipEntry* find(const std::string& entryName) const;
    /// Decompressed content, CRC-checked. Throws ArchiveError.
    std::string read(const ZipEntry& e) const;
    std::string read(const std::string& entryName) const;
    const std::string& name() const { return mName; }

private:
    struct Closer {
        void operator()(struct zip* z) const;
    };
    std::unique_ptr<std::string> mData; // read in place by libzip: its address must not change
    std::string mName;
    std::vector<ZipEntry> mEntries;
    std::unique_ptr<struct zip, Closer> mZip;
};

/// Decompress gzip data (one or more members). Throws ArchiveError naming
/// `name` for truncated or corrupt data. `maxSize` guards against bombs.
std::string gunzip(std::string_view data, const std::string& name, std::size_t maxSize = 64u << 20);

enum class ContainerKind { Zip, Gzip, Plain };
/// By magic bytes: "PK\3\4" (or an empty "PK\5\6") = ZIP, 1f 8b = gzip.
ContainerKind detectContainer(std::string_view data);

/// Read a file's bytes; throws ArchiveError naming it if it cannot be read.
std::string readFileBytes(const std::string& path);

} // namespace designer
