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
  const std::string e =
      error_of("<?xml version='1.0'?>\n<osm>\n<way id=\"5>\n\n<nd ref=\"1\"/></way>\n</osm>\n");
  EXPECT_NE(e.find("t.osm:3: malformed XML: not well-formed (invalid token) at line 5, column 1"),
            std::string::npos)
      << e;
}

TEST(OsmXml, MismatchedAndUnclosedElementsAreErrors) {
  std::string e = error_of("<osm>\n<way id=\"1\">\n</node>\n</osm>");
  EXPECT_NE(e.find("t.osm:3: malformed XML: mismatched tag"), std::string::npos) << e;
  e = error_of("<osm>\n<way id=\"1\"><nd ref=\"2\"/>\n");  // a truncated download
  EXPECT_NE(e.find("t.osm:3: malformed XML: the file ends inside an element (truncated?)"), std::string::npos)
      << e;
  e = error_of("<osm/>\n<osm/>\n");
  EXPECT_NE(e.find("t.osm:2: malformed XML: junk after document element"), std::string::npos) << e;
}

TEST(OsmXml, EntityErrorsNameTheLine) {
  std::string e = error_of(osm("<node id=\"1\" lat=\"1\" lon=\"2\">\n<tag k=\"a\" v=\"&nbsp;\"/></node>"));
  EXPECT_NE(e.find("t.osm:4: malformed XML: undefined entity"), std::string::npos) << e;
  e = error_of(osm("<node id=\"1\" lat=\"1\" lon=\"2\">\n<tag k=\"a\" v=\"&#0;\"/></node>"));
  EXPECT_NE(e.find("t.osm:4: malformed XML: reference to invalid character number"), std::string::npos) << e;
}

TEST(OsmXml, ADtdIsRefusedSoNoEntityCanExpand) {
  const std::string lol =
      "<?xml version=\"1.0\"?>\n<!DOCTYPE osm [\n<!ENTITY a \"aaaaaaaaaa\">\n<!ENTITY b "
      "\"&a;&a;&a;&a;&a;\">\n]>\n"
      "<osm><node id=\"1\" lat=\"1\" lon=\"2\"><tag k=\"x\" v=\"&b;\"/></node></osm>";
  const std::string e = error_of(lol);
  EXPECT_NE(e.find("t.osm:2: a DOCTYPE with a DTD is not supported"), std::string::npos) << e;
  // A bare DOCTYPE (no DTD) is harmless and read as before.
  EXPECT_EQ(error_of("<!DOCTYPE osm>\n<osm/>"), "(no error)");
}

TEST(OsmXml, EmptyOrForeignFilesAreNotOsm) {
  EXPECT_NE(error_of("").find("t.osm: not OpenStreetMap XML: no <osm> element"), std::string::npos);
  EXPECT_NE(error_of("  \n ").find("t.osm: not OpenStreetMap XML: no <osm> element"), std::string::npos);
  EXPECT_NE(error_of("<gpx><trk/></gpx>").find("no <osm> element"), std::string::npos);
  const std::string e = error_of(std::string("\x00\x01 binary", 9));
  EXPECT_NE(e.find("t.osm:1: malformed XML: not well-formed (invalid token)"), std::string::npos) << e;
}

TEST(OsmXml, RuleErrorsNameTheLineOfTheirElement) {
  std::string e = error_of(osm("<node id=\"1\" lat=\"1\" lon=\"2\"/>\n<way id=\"w\">\n</way>"));
  EXPECT_NE(e.find("t.osm:4: <way> has no numeric id"), std::string::npos) << e;
  e = error_of(osm("<way id=\"1\">\n<nd\n ref=\"x\"/></way>"));
  EXPECT_NE(e.find("t.osm:4: <nd> has no numeric ref"), std::string::npos) << e;
}
