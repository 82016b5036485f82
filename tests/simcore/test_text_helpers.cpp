// The one XML escape (simcore::xmlEscape) and the one XML-or-CSV guess
// (simcore::looksLikeXml) that every writer and reader of the project uses.
// Expected strings are written out by hand from the XML 1.0 rules.
#include <QtTest>

#include <string>

#include <tinyxml2.h>

#include "simcore/core/sniff.h"
#include "simcore/core/xml_escape.h"

using namespace simcore;

class TestTextHelpers : public QObject {
    Q_OBJECT
private slots:
    void textEscapesMarkupOnly()
    {
        QCOMPARE(xmlEscape("a & b < c > d"), std::string("a &amp; b &lt; c &gt; d"));
        // Quotes and line ends need no escape in element text.
        QCOMPARE(xmlEscape("say \"hi\"\n\tx\r"), std::string("say \"hi\"\n\tx\r"));
        QCOMPARE(xmlEscape(""), std::string());
        // Already-escaped text is escaped again (the escape is not idempotent).
        QCOMPARE(xmlEscape("&amp;"), std::string("&amp;amp;"));
    }

    void attributeEscapesQuotesAndLineEnds()
    {
        QCOMPARE(xmlEscape("a&b<c>d\"e", XmlContext::Attribute), std::string("a&amp;b&lt;c&gt;d&quot;e"));
        QCOMPARE(xmlEscape("x\ny\tz\r", XmlContext::Attribute), std::string("x&#10;y&#9;z&#13;"));
        // An apostrophe is safe inside double quotes.
        QCOMPARE(xmlEscape("it's", XmlContext::Attribute), std::string("it's"));
    }

    void utf8PassesThrough()
    {
        const std::string s = "\xC3\xA9t\xC3\xA9 \xE2\x86\x92 5\xC2\xB0";
        QCOMPARE(xmlEscape(s), s);
        QCOMPARE(xmlEscape(s, XmlContext::Attribute), s);
    }

    void roundTripsThroughAnXmlParser()
    {
        // What an XML reader gives back is the original string, in both
        // contexts (attribute normalisation would turn a raw newline into a space).
        const std::string s = "R&D <v2> \"fast\"\nline two\ttab";
        const std::string doc = "<r a=\"" + xmlEscape(s, XmlContext::Attribute) + "\">" + xmlEscape(s) + "</r>";
        tinyxml2::XMLDocument d;
        QCOMPARE(d.Parse(doc.c_str()), tinyxml2::XML_SUCCESS);
        QCOMPARE(std::string(d.RootElement()->Attribute("a")), s);
        QCOMPARE(std::string(d.RootElement()->GetText()), s);
    }

    void sniffsXml()
    {
        QVERIFY(looksLikeXml("<?xml version=\"1.0\"?><WindProfile/>"));
        QVERIFY(looksLikeXml("<SimulationOutput>"));
        QVERIFY(looksLikeXml(" \t\r\n\n<a/>"));
        QVERIFY(looksLikeXml("\xEF\xBB\xBF<a/>"));       // UTF-8 byte order mark
        QVERIFY(looksLikeXml("\xEF\xBB\xBF\r\n  <a/>")); // mark, then blank lines
    }

    void sniffsCsvAndOtherText()
    {
        QVERIFY(!looksLikeXml("altitude,speed,direction\n0,5,270\n"));
        QVERIFY(!looksLikeXml("INDEX,ID_STR,ID_STAGE_STR,TIME_SECONDS_DOUBLE\n"));
        QVERIFY(!looksLikeXml("; RASP motor\nC6 18 70 0 0.0108 0.0202 Estes\n"));
        QVERIFY(!looksLikeXml("0 <1"));
        QVERIFY(!looksLikeXml(""));
        QVERIFY(!looksLikeXml(" \n\t"));
        QVERIFY(!looksLikeXml("\xEF\xBB\xBF"));
        // Only a real byte order mark is skipped.
        QVERIFY(!looksLikeXml("\xEF\x41\x42<a/>"));
    }
};

QTEST_GUILESS_MAIN(TestTextHelpers)
#include "test_text_helpers.moc"
