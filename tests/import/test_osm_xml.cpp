// @brief The .osm reader's XML layer (expat): what it accepts beyond plain UTF-8 tags, and the
// file:line and reason of every kind of malformed XML.
#include <gtest/gtest.h>

#include <string>

#include "assets/import/footprints.hpp"

using namespace wifixr::assets;

namespace {

const char* kSquare = R"(<node id="1" lat="38.98" lon="-76.94"/><node id="2" lat="38.981" lon="-76.94"/>
<node id="3" lat="38.981" lon="-76.941"/><way id="9"><nd ref="1"/><nd ref="2"/><nd ref="3"/><nd ref="1"/>)";

std::string osm(const std::string& body) {
  return "<?xml version=\"1.0\"?>\n<osm version=\"0.6\">\n" + body + "\n</osm>\n";
}

std::string error_of(const std::string& text) {
  auto r = parse_osm_xml("t.osm", text);
  if (r.ok()) return "(no error)";
  return r.error().message();
}

// Whether the error `text` gives says `part` (both shown when it does not).
::testing::AssertionResult error_says(const std::string& text, const std::string& part) {
  const std::string e = error_of(text);
  if (e.find(part) != std::string::npos) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "the error \"" << e << "\" does not say \"" << part << "\"";
}

}  // namespace

TEST(OsmXml, CommentsCdataProcessingInstructionsAndReferences) {
  const std::string text =
      osm(std::string("<!-- <way id=\"77\"> in a comment -->\n<?josm ignore?>\n") + kSquare +
          "<![CDATA[ <nd ref=\"5\"/> ]]>\n"
          R"(<tag k="building" v="yes"/><tag k="name" v="A &amp; B &lt;&#x263A;&#65;&gt;"/></way>)");
  auto r = parse_osm_xml("t.osm", text);
  ASSERT_TRUE(r.ok()) << r.error().message();
  ASSERT_EQ(r->features.size(), 1u);
  EXPECT_EQ(r->features[0].id, "way/9");
  EXPECT_EQ(r->features[0].tags.at("name"), "A & B <\u263AA>");
  EXPECT_EQ(r->features[0].polygons[0].rings[0].size(), 4u);
}

TEST(OsmXml, ADeclaredLatin1FileIsReadAsUtf8) {
  const std::string text = "<?xml version=\"1.0\" encoding=\"ISO-8859-1\"?>\n<osm>" + std::string(kSquare) +
                           "<tag k=\"building\" v=\"yes\"/><tag k=\"name\" v=\"Caf\xE9\"/></way></osm>";
  auto r = parse_osm_xml("t.osm", text);
  ASSERT_TRUE(r.ok()) << r.error().message();
  ASSERT_EQ(r->features.size(), 1u);
  EXPECT_EQ(r->features[0].tags.at("name"), "Caf\xC3\xA9");
}

TEST(OsmXml, AnUnclosedQuoteIsPlacedAtItsTagAndWhereExpatNoticedIt) {
  EXPECT_TRUE(error_says("<?xml version='1.0'?>\n<osm>\n<way id=\"5>\n\n<nd ref=\"1\"/></way>\n</osm>\n",
                         "t.osm:3: malformed XML: not well-formed (invalid token) at line 5, column 1"));
}

TEST(OsmXml, MismatchedAndUnclosedElementsAreErrors) {
  EXPECT_TRUE(error_says("<osm>\n<way id=\"1\">\n</node>\n</osm>", "t.osm:3: malformed XML: mismatched tag"));
  EXPECT_TRUE(error_says("<osm>\n<way id=\"1\"><nd ref=\"2\"/>\n",  // a truncated download
                         "t.osm:3: malformed XML: the file ends inside an element (truncated?)"));
  EXPECT_TRUE(error_says("<osm/>\n<osm/>\n", "t.osm:2: malformed XML: junk after document element"));
}

TEST(OsmXml, EntityErrorsNameTheLine) {
  EXPECT_TRUE(error_says(osm("<node id=\"1\" lat=\"1\" lon=\"2\">\n<tag k=\"a\" v=\"&nbsp;\"/></node>"),
                         "t.osm:4: malformed XML: undefined entity"));
  EXPECT_TRUE(error_says(osm("<node id=\"1\" lat=\"1\" lon=\"2\">\n<tag k=\"a\" v=\"&#0;\"/></node>"),
                         "t.osm:4: malformed XML: reference to invalid character number"));
}

TEST(OsmXml, ADtdIsRefusedSoNoEntityCanExpand) {
  const std::string lol =
      "<?xml version=\"1.0\"?>\n<!DOCTYPE osm [\n<!ENTITY a \"aaaaaaaaaa\">\n<!ENTITY b "
      "\"&a;&a;&a;&a;&a;\">\n]>\n"
      "<osm><node id=\"1\" lat=\"1\" lon=\"2\"><tag k=\"x\" v=\"&b;\"/></node></osm>";
  EXPECT_TRUE(error_says(lol, "t.osm:2: a DOCTYPE with a DTD is not supported"));
  // A bare DOCTYPE (no DTD) is harmless and read as before.
  EXPECT_EQ(error_of("<!DOCTYPE osm>\n<osm/>"), "(no error)");
}

TEST(OsmXml, EmptyOrForeignFilesAreNotOsm) {
  EXPECT_TRUE(error_says("", "t.osm: not OpenStreetMap XML: no <osm> element"));
  EXPECT_TRUE(error_says("  \n ", "t.osm: not OpenStreetMap XML: no <osm> element"));
  EXPECT_TRUE(error_says("<gpx><trk/></gpx>", "no <osm> element"));
  EXPECT_TRUE(error_says(std::string("\x00\x01 binary", 9),
                         "t.osm:1: malformed XML: not well-formed (invalid token)"));
}

TEST(OsmXml, RuleErrorsNameTheLineOfTheirElement) {
  EXPECT_TRUE(error_says(osm("<node id=\"1\" lat=\"1\" lon=\"2\"/>\n<way id=\"w\">\n</way>"),
                         "t.osm:4: <way> has no numeric id"));
  EXPECT_TRUE(error_says(osm("<way id=\"1\">\n<nd\n ref=\"x\"/></way>"), "t.osm:4: <nd> has no numeric ref"));
}
