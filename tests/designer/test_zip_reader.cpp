// The ZIP side of OpenRocket's containers, read by libzip
// (designer/formats/zip_reader.h): entries, sizes and CRCs as `unzip -lv`
// lists them (tests/data/zip/README.md), ZIP64, and an error naming the
// archive for every kind of damage or unsupported entry.
#include <QtTest>

#include <QFile>

#include "designer/formats/zip_reader.h"

using namespace designer;

namespace {

const std::string kDir = ROCKETSIM_TEST_DATA_DIR "/zip/";

std::string rocketText()
{
    std::string s;
    for (int i = 0; i < 20; ++i)
        s += "<openrocket version=\"1.9\">hello rocket</openrocket>\n";
    return s;
}

// The ArchiveError message of f ("" if none is thrown).
template <class F> QString errorOf(F f)
{
    try {
        f();
    } catch (const ArchiveError& e) {
        return QString::fromStdString(e.what());
    }
    return {};
}

} // namespace

class TestZipReader : public QObject {
    Q_OBJECT
private slots:
    void entriesAsUnzipListsThem()
    {
        const ZipArchive z = ZipArchive::fromFile(kDir + "deflate_comment.zip");
        QCOMPARE(z.entries().size(), std::size_t(2));
        const ZipEntry* e = z.find("rocket.ork");
        QVERIFY(e);
        QCOMPARE(e->method, std::uint16_t(8));
        QCOMPARE(e->uncompressedSize, std::uint64_t(1040));
        QCOMPARE(e->compressedSize, std::uint64_t(52));
        QCOMPARE(e->crc32, std::uint32_t(0xbc27f59f));
        QCOMPARE(z.read(*e), rocketText());
        QCOMPARE(z.read("notes/readme.txt"), std::string("not a rocket\n"));
        QCOMPARE(z.find("notes/readme.txt")->crc32, std::uint32_t(0x4715eb30));
        QVERIFY(!z.find("missing"));
        const QString missing = errorOf([&] { (void)z.read("missing"); });
        QVERIFY2(missing.startsWith(QString::fromStdString(kDir) + "deflate_comment.zip: no entry 'missing'"),
            qPrintable(missing));
    }

    void zip64()
    {
        const ZipArchive z = ZipArchive::fromFile(kDir + "zip64.zip");
        QCOMPARE(z.read("rocket.ork"), rocketText());
    }

    void archiveMovesWithItsData()
    {
        // The bytes are read in place: a moved archive must still read.
        ZipArchive a = ZipArchive::fromFile(kDir + "deflate_comment.zip");
        ZipArchive b(std::move(a));
        QCOMPARE(b.read("rocket.ork"), rocketText());
    }

    void unsupportedEntriesNameTheArchiveAndEntry()
    {
        const QString bz = errorOf([] { (void)ZipArchive::fromFile(kDir + "bzip2.zip").read("rocket.ork"); });
        QVERIFY2(bz.contains("bzip2.zip (rocket.ork): unsupported ZIP compression method 12"), qPrintable(bz));
        const QString enc = errorOf([] { (void)ZipArchive::fromFile(kDir + "encrypted_flag.zip").read("rocket.ork"); });
        QVERIFY2(
            enc.contains("encrypted_flag.zip (rocket.ork): encrypted ZIP entries are not supported"), qPrintable(enc));
    }

    void damageIsReportedWithTheArchiveName()
    {
        QFile f(QString::fromStdString(kDir + "deflate_comment.zip"));
        QVERIFY(f.open(QIODevice::ReadOnly));
        const QByteArray raw = f.readAll();
        const std::string good(raw.constData(), static_cast<std::size_t>(raw.size()));
        const auto err = [](std::string bytes) {
            return errorOf([&] { (void)ZipArchive(std::move(bytes), "cut.ork").read("rocket.ork"); });
        };
        // cut anywhere before the end of the central directory
        for (std::size_t n : {std::size_t(0), std::size_t(10), good.size() / 2, good.size() - 251})
            QVERIFY2(err(good.substr(0, n)).startsWith("cut.ork: truncated"), qPrintable(err(good.substr(0, n))));
        // a flipped byte in the compressed data: the inflater or the CRC objects
        std::string bad = good;
        bad[30 + 10 + 20] = static_cast<char>(bad[30 + 10 + 20] ^ 0x55);
        const QString m = err(bad);
        QVERIFY2(m.startsWith("cut.ork (rocket.ork): ") && (m.contains("CRC") || m.contains("corrupt")), qPrintable(m));
        QVERIFY(errorOf([] { (void)ZipArchive::fromFile(kDir + "absent.zip"); }).contains("absent.zip: cannot open"));
    }
};

QTEST_GUILESS_MAIN(TestZipReader)
#include "test_zip_reader.moc"
