#include "designer/formats/zip_reader.h"

#include <algorithm>
#include <cstring>
#include <fstream>
#include <sstream>

#include <zlib.h>

namespace designer {

namespace {

constexpr std::uint32_t kLocalSig = 0x04034b50;
constexpr std::uint32_t kCentralSig = 0x02014b50;
constexpr std::uint32_t kEndSig = 0x06054b50;
constexpr std::uint64_t kMaxEntrySize = 64u << 20; // refuse to inflate more than 64 MiB (a rocket.ork is ~20 kB)

std::uint16_t le16(const std::string& d, std::size_t at)
{
    return static_cast<std::uint16_t>(static_cast<unsigned char>(d[at]) | (static_cast<unsigned char>(d[at + 1]) << 8));
}
std::uint32_t le32(const std::string& d, std::size_t at)
{
    return static_cast<std::uint32_t>(le16(d, at)) | (static_cast<std::uint32_t>(le16(d, at + 2)) << 16);
}

/// Raw (headerless) deflate stream of a ZIP entry.
std::string inflateRaw(const char* src, std::size_t srcLen, std::uint64_t expected, const std::string& what)
{
    std::string out;
    out.resize(static_cast<std::size_t>(expected));
    z_stream zs{};
    if (inflateInit2(&zs, -MAX_WBITS) != Z_OK)
        throw ArchiveError(what + ": zlib initialisation failed");
    zs.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(src));
    zs.avail_in = static_cast<uInt>(srcLen);
    zs.next_out = reinterpret_cast<Bytef*>(out.data());
    zs.avail_out = static_cast<uInt>(out.size());
    const int rc = inflate(&zs, Z_FINISH);
    const std::size_t produced = out.size() - zs.avail_out;
    inflateEnd(&zs);
    if (rc != Z_STREAM_END) {
        if (rc == Z_BUF_ERROR && zs.avail_in == 0)
            throw ArchiveError(what + ": compressed data is truncated");
        if (rc == Z_BUF_ERROR)
            throw ArchiveError(what + ": data larger than its recorded size");
        throw ArchiveError(what + ": corrupt compressed data (" + (zs.msg ? zs.msg : "zlib error") + ")");
    }
    if (produced != expected)
        throw ArchiveError(what + ": size differs from the central directory");
    return out;
}

} // namespace

ZipArchive::ZipArchive(std::string data, std::string name) : mData(std::move(data)), mName(std::move(name))
{
    const std::size_t n = mData.size();
    if (n < 22)
        throw ArchiveError(mName + ": truncated ZIP archive (" + std::to_string(n) + " bytes)");
    // End of central directory: the last 22 bytes plus a comment of up to 64 KiB.
    std::size_t eocd = std::string::npos;
    const std::size_t lowest = n > 22 + 65535 ? n - 22 - 65535 : 0;
    for (std::size_t p = n - 22 + 1; p-- > lowest;) {
        if (le32(mData, p) == kEndSig) {
            eocd = p;
            break;
        }
    }
    if (eocd == std::string::npos)
        throw ArchiveError(mName + ": truncated or damaged ZIP archive (no end of central directory)");
    const std::uint16_t count = le16(mData, eocd + 10);
    const std::uint32_t cdSize = le32(mData, eocd + 12);
    const std::uint32_t cdOffset = le32(mData, eocd + 16);
    if (count == 0xffff || cdOffset == 0xffffffffu)
        throw ArchiveError(mName + ": ZIP64 archives are not supported");
    if (static_cast<std::uint64_t>(cdOffset) + cdSize > eocd)
        throw ArchiveError(mName + ": truncated ZIP archive (central directory outside the file)");
    std::size_t p = cdOffset;
    for (std::uint16_t i = 0; i < count; ++i) {
        if (p + 46 > eocd || le32(mData, p) != kCentralSig)
            throw ArchiveError(mName + ": damaged ZIP central directory at entry " + std::to_string(i + 1));
        ZipEntry e;
        const std::uint16_t flags = le16(mData, p + 8);
        e.method = le16(mData, p + 10);
        e.crc32 = le32(mData, p + 16);
        e.compressedSize = le32(mData, p + 20);
        e.uncompressedSize = le32(mData, p + 24);
        const std::uint16_t nameLen = le16(mData, p + 28);
        const std::uint16_t extraLen = le16(mData, p + 30);
        const std::uint16_t commentLen = le16(mData, p + 32);
        e.localHeaderOffset = le32(mData, p + 42);
        if (p + 46 + nameLen + extraLen + commentLen > eocd)
            throw ArchiveError(mName + ": damaged ZIP central directory at entry " + std::to_string(i + 1));
        e.name = mData.substr(p + 46, nameLen);
        if (flags & 1u)
            e.method = 0xfffe; // encrypted: refused on read
        mEntries.push_back(std::move(e));
        p += 46 + nameLen + extraLen + commentLen;
    }
}

ZipArchive ZipArchive::fromFile(const std::string& path) { return ZipArchive(readFileBytes(path), path); }

const ZipEntry* ZipArchive::find(const std::string& entryName) const
{
    for (const auto& e : mEntries)
        if (e.name == entryName)
            return &e;
    return nullptr;
}

std::string ZipArchive::read(const std::string& entryName) const
{
    const ZipEntry* e = find(entryName);
    if (!e)
        throw ArchiveError(mName + ": no entry '" + entryName + "' in the ZIP archive");
    return read(*e);
}

std::string ZipArchive::read(const ZipEntry& e) const
{
    const std::string what = mName + " (" + e.name + ")";
    const std::size_t h = static_cast<std::size_t>(e.localHeaderOffset);
    if (h + 30 > mData.size() || le32(mData, h) != kLocalSig)
        throw ArchiveError(what + ": truncated or damaged ZIP local header");
    const std::size_t start = h + 30 + le16(mData, h + 26) + le16(mData, h + 28);
    if (start + e.compressedSize > mData.size())
        throw ArchiveError(what + ": truncated ZIP entry (" +
            std::to_string(mData.size() - std::min(start, mData.size())) + " of " + std::to_string(e.compressedSize) +
            " bytes)");
    if (e.uncompressedSize > kMaxEntrySize)
        throw ArchiveError(what + ": entry too large");
    std::string out;
    if (e.method == 0) {
        if (e.compressedSize != e.uncompressedSize)
            throw ArchiveError(what + ": stored entry with inconsistent sizes");
        out = mData.substr(start, static_cast<std::size_t>(e.compressedSize));
    } else if (e.method == 8) {
        out = inflateRaw(mData.data() + start, static_cast<std::size_t>(e.compressedSize), e.uncompressedSize, what);
    } else if (e.method == 0xfffe) {
        throw ArchiveError(what + ": encrypted ZIP entries are not supported");
    } else {
        throw ArchiveError(what + ": unsupported ZIP compression method " + std::to_string(e.method));
    }
    const auto crc = static_cast<std::uint32_t>(
        crc32(0L, reinterpret_cast<const Bytef*>(out.data()), static_cast<uInt>(out.size())));
    if (crc != e.crc32)
        throw ArchiveError(what + ": CRC mismatch (damaged archive)");
    return out;
}

std::string gunzip(std::string_view data, const std::string& name, std::size_t maxSize)
{
    std::string out;
    z_stream zs{};
    // 16 + MAX_WBITS: gzip wrapper only
    if (inflateInit2(&zs, 16 + MAX_WBITS) != Z_OK)
        throw ArchiveError(name + ": zlib initialisation failed");
    zs.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(data.data()));
    zs.avail_in = static_cast<uInt>(data.size());
    char buf[65536];
    int rc = Z_OK;
    while (true) {
        zs.next_out = reinterpret_cast<Bytef*>(buf);
        zs.avail_out = sizeof buf;
        rc = inflate(&zs, Z_NO_FLUSH);
        out.append(buf, sizeof buf - zs.avail_out);
        if (out.size() > maxSize) {
            inflateEnd(&zs);
            throw ArchiveError(name + ": gzip content too large");
        }
        if (rc == Z_STREAM_END) {
            // concatenated members: continue if more gzip data follows
            if (zs.avail_in >= 2 && zs.next_in[0] == 0x1f && zs.next_in[1] == 0x8b) {
                inflateReset(&zs);
                continue;
            }
            break;
        }
        if (rc == Z_BUF_ERROR && zs.avail_in == 0) {
            inflateEnd(&zs);
            throw ArchiveError(name + ": truncated gzip data");
        }
        if (rc != Z_OK) {
            const std::string msg = zs.msg ? zs.msg : "zlib error";
            inflateEnd(&zs);
            throw ArchiveError(name + ": corrupt gzip data (" + msg + ")");
        }
    }
    inflateEnd(&zs);
    return out;
}

ContainerKind detectContainer(std::string_view d)
{
    if (d.size() >= 4 && d[0] == 'P' && d[1] == 'K' && ((d[2] == 3 && d[3] == 4) || (d[2] == 5 && d[3] == 6)))
        return ContainerKind::Zip;
    if (d.size() >= 2 && static_cast<unsigned char>(d[0]) == 0x1f && static_cast<unsigned char>(d[1]) == 0x8b)
        return ContainerKind::Gzip;
    return ContainerKind::Plain;
}

std::string readFileBytes(const std::string& path)
{
    std::ifstream in(path, std::ios::binary);
    if (!in)
        throw ArchiveError(path + ": cannot open file");
    std::ostringstream ss;
    ss << in.rdbuf();
    if (in.bad())
        throw ArchiveError(path + ": read error");
    return ss.str();
}

} // namespace designer
