#include "designer/formats/zip_reader.h"

#include <fstream>
#include <sstream>

#include <zip.h>
#include <zlib.h>

namespace designer {

namespace {

constexpr std::uint64_t kMaxEntrySize = 64u << 20; // refuse to inflate more than 64 MiB (a rocket.ork is ~20 kB)

// libzip's error, in the words the import reports (a cut download is the
// usual cause, so "truncated" is said where the library cannot tell).
std::string describe(zip_error_t* err)
{
    switch (zip_error_code_zip(err)) {
    case ZIP_ER_NOZIP:
        return "truncated or damaged ZIP archive (no end of central directory)";
    case ZIP_ER_INCONS:
        return "truncated or damaged ZIP archive (" + std::string(zip_error_strerror(err)) + ")";
    case ZIP_ER_EOF:
    case ZIP_ER_SEEK:
    case ZIP_ER_READ:
        return "truncated ZIP archive (" + std::string(zip_error_strerror(err)) + ")";
    case ZIP_ER_CRC:
        return "CRC mismatch (damaged archive)";
    case ZIP_ER_MULTIDISK:
        return "multi-disk ZIP archives are not supported";
    case ZIP_ER_ENCRNOTSUPP:
    case ZIP_ER_NOPASSWD:
    case ZIP_ER_WRONGPASSWD:
        return "encrypted ZIP entries are not supported";
    case ZIP_ER_COMPNOTSUPP:
        return "unsupported ZIP compression method";
    case ZIP_ER_COMPRESSED_DATA:
    case ZIP_ER_ZLIB:
        return "corrupt compressed data (" + std::string(zip_error_strerror(err)) + ")";
    default:
        return zip_error_strerror(err);
    }
}

} // namespace

void ZipArchive::Closer::operator()(zip_t* z) const { zip_discard(z); }

ZipArchive::ZipArchive(std::string data, std::string name)
    : mData(std::make_unique<std::string>(std::move(data))), mName(std::move(name))
{
    // libzip opens zero bytes as a new, empty archive; here it is a cut file.
    if (mData->empty())
        throw ArchiveError(mName + ": truncated ZIP archive (0 bytes)");
    zip_error_t err;
    zip_error_init(&err);
    // The source reads mData in place (freep = 0); the archive owns the
    // source once opened, and discards it with itself.
    zip_source_t* src = zip_source_buffer_create(mData->data(), mData->size(), 0, &err);
    if (!src) {
        const std::string what = describe(&err);
        zip_error_fini(&err);
        throw ArchiveError(mName + ": " + what);
    }
    zip_t* z = zip_open_from_source(src, ZIP_RDONLY | ZIP_CHECKCONS, &err);
    if (!z) {
        zip_source_free(src);
        const std::string what = describe(&err);
        zip_error_fini(&err);
        throw ArchiveError(mName + ": " + what);
    }
    zip_error_fini(&err);
    mZip.reset(z);

    const zip_int64_t n = zip_get_num_entries(z, 0);
    for (zip_int64_t i = 0; i < n; ++i) {
        zip_stat_t st;
        zip_stat_init(&st);
        if (zip_stat_index(z, static_cast<zip_uint64_t>(i), 0, &st) != 0)
            throw ArchiveError(mName + ": damaged ZIP central directory at entry " + std::to_string(i + 1) + " (" +
                describe(zip_get_error(z)) + ")");
        ZipEntry e;
        e.index = static_cast<std::uint64_t>(i);
        e.name = (st.valid & ZIP_STAT_NAME) && st.name ? st.name : "";
        e.method = static_cast<std::uint16_t>(st.comp_method);
        e.crc32 = st.crc;
        e.compressedSize = st.comp_size;
        e.uncompressedSize = st.size;
        e.encrypted = (st.valid & ZIP_STAT_ENCRYPTION_METHOD) && st.encryption_method != ZIP_EM_NONE;
        mEntries.push_back(std::move(e));
    }
}

ZipArchive::~ZipArchive() = default;
ZipArchive::ZipArchive(ZipArchive&&) noexcept = default;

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
    if (e.encrypted)
        throw ArchiveError(what + ": encrypted ZIP entries are not supported");
    if (e.method != ZIP_CM_STORE && e.method != ZIP_CM_DEFLATE)
        throw ArchiveError(what + ": unsupported ZIP compression method " + std::to_string(e.method));
    if (e.uncompressedSize > kMaxEntrySize)
        throw ArchiveError(what + ": entry too large");
    zip_t* z = mZip.get();
    zip_file_t* f = zip_fopen_index(z, e.index, 0);
    if (!f)
        throw ArchiveError(what + ": " + describe(zip_get_error(z)));
    // Read to the end (libzip checks the CRC there), never past the size
    // recorded in the central directory.
    std::string out(static_cast<std::size_t>(e.uncompressedSize) + 1, '\0');
    std::size_t got = 0;
    for (;;) {
        const zip_int64_t r = zip_fread(f, out.data() + got, out.size() - got);
        if (r < 0) {
            const std::string msg = describe(zip_file_get_error(f));
            zip_fclose(f);
            throw ArchiveError(what + ": " + msg);
        }
        if (r == 0)
            break;
        got += static_cast<std::size_t>(r);
        if (got > e.uncompressedSize) {
            zip_fclose(f);
            throw ArchiveError(what + ": data larger than its recorded size");
        }
    }
    zip_fclose(f);
    if (got != e.uncompressedSize)
        throw ArchiveError(what + ": size differs from the central directory");
    out.resize(got);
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
