// @brief GeoJSON and OpenStreetMap XML footprints through import_campus: tag rules, holes,
// MultiPolygons, heights, skipped features, bad input.
#include <gtest/gtest.h>

#include <algorithm>

#include "assets/import/building_tags.hpp"
#include "assets/import/campus_import.hpp"
#include "assets/scene/gltf_mesh.hpp"
#include "assets/scene/scene.hpp"
#include "import_test_util.hpp"
#include "mesh_checks.hpp"

using namespace wifixr;
using namespace wifixr::assets;
using test::ring_json;
using test::square_enu;

namespace {

std::string feature(const std::string& id, const std::string& props, const std::string& geometry) {
  return R"({"type": "Feature", "id": ")" + id + R"(", "properties": {)" + props + R"(}, "geometry": )" +
         geometry + "}";
}
std::string polygon(const std::vector<std::vector<glm::dvec2>>& rings) {
  std::string s = R"({"type": "Polygon", "coordinates": [)";
  for (std::size_t i = 0; i < rings.size(); ++i) s += (i ? ", " : "") + ring_json(rings[i]);
  return s + "]}";
}
std::string collection(const std::vector<std::string>& features) {
  std::string s = "{\"type\": \"FeatureCollection\", \"features\": [\n";
  for (std::size_t i = 0; i < features.size(); ++i) s += (i ? ",\n" : "") + features[i];
  return s + "\n]}\n";
}

std::size_t count(const CampusImportSummary& s, const std::string& category) {
  return std::size_t(std::count_if(s.skipped.begin(), s.skipped.end(),
                                   [&](const Skipped& k) { return k.category == category; }));
}
bool mentions(const CampusImportSummary& s, const std::string& category, const std::string& text) {
  return std::any_of(s.skipped.begin(), s.skipped.end(), [&](const Skipped& k) {
    return k.category == category && k.message.find(text) != std::string::npos;
  });
}

/// Highest vertex z of the mesh over the ENU box [x0, x1] × [y0, y1].
float top_over(const Mesh& m, double x0, double y0, double x1, double y1) {
  float z = -1;
  for (const auto& v : m.vertices) {
    if (v.position.x >= x0 - 0.01 && v.position.x <= x1 + 0.01 && v.position.y >= y0 - 0.01 &&
        v.position.y <= y1 + 0.01) {
      z = std::max(z, v.position.z);
    }
  }
  return z;
}

CampusImportOptions options_with_origin() {
  CampusImportOptions o;
  o.origin = test::kOrigin;
  o.map_pixels = 256;
  return o;
}

}  // namespace

TEST(BuildingTags, LengthsWithUnitsAndTheHeightRules) {
  EXPECT_EQ(parse_length_m("12"), 12.0);
  EXPECT_EQ(parse_length_m(" 12 m"), 12.0);
  EXPECT_EQ(parse_length_m("12.5m"), 12.5);
  EXPECT_EQ(parse_length_m("3 metres"), 3.0);
  EXPECT_NEAR(*parse_length_m("40 ft"), 12.192, 1e-9);
  EXPECT_NEAR(*parse_length_m("10'"), 3.048, 1e-9);
  EXPECT_FALSE(parse_length_m("tall"));
  EXPECT_FALSE(parse_length_m("12 storeys"));
  EXPECT_FALSE(parse_length_m(""));

  HeightRules rules;
  auto levels = building_heights({{"building", "yes"}, {"building:levels", "4"}}, rules);
  ASSERT_TRUE(levels.ok());
  EXPECT_DOUBLE_EQ(levels->top_m, 4 * 3.2);
  EXPECT_EQ(levels->source, HeightRange::Source::kLevels);
  auto raised = building_heights(
      {{"building:part", "yes"}, {"building:levels", "5"}, {"building:min_level", "2"}}, rules);
  ASSERT_TRUE(raised.ok());
  EXPECT_DOUBLE_EQ(raised->base_m, 6.4);
  auto fallback =
      building_heights({{"building", "yes"}, {"height", "tall"}, {"building:levels", "2"}}, rules);
  ASSERT_TRUE(fallback.ok());
  EXPECT_DOUBLE_EQ(fallback->top_m, 6.4);
  EXPECT_NE(fallback->note.find("tall"), std::string::npos);
  auto upside_down = building_heights({{"building", "yes"}, {"height", "5"}, {"min_height", "8"}}, rules);
  EXPECT_FALSE(upside_down.ok());
  EXPECT_EQ(building_role({{"building", "no"}}), BuildingRole::kNone);
  EXPECT_EQ(building_role({{"building:part", "yes"}}), BuildingRole::kPart);
}

TEST(GeoJsonImport, HoleMultiPolygonLevelsStringHeightAndNonBuildings) {
  const auto dir = test::scratch_dir();
  const std::string multi = R"({"type": "MultiPolygon", "coordinates": [[)" +
                            ring_json(square_enu(60, 0, 10)) + "], [" + ring_json(square_enu(80, 0, 10)) +
                            "]]}";
  const auto file = test::write_text(
      dir / "campus.geojson",
      collection({
          feature("courtyard", R"("building": "yes", "height": "12 m")",
                  polygon({square_enu(0, 0, 40), square_enu(10, 10, 20)})),
          feature("twin", R"("building": "university", "building:levels": 3)", multi),
          feature("tower", R"("building": "yes", "height": "45 ft")", polygon({square_enu(-40, 0, 10)})),
          feature("annex", R"("building:part": "yes", "min_height": 4, "height": 8)",
                  polygon({square_enu(0, -30, 10)})),
          feature("plain", R"("building": "yes")", polygon({square_enu(0, 60, 10)})),
          feature("park", R"("leisure": "park")", polygon({square_enu(-80, -80, 30)})),
          feature("bench", R"("building": "yes")",
                  R"({"type": "Point", "coordinates": [-76.9426, 38.9869]})"),
      }));
  auto o = options_with_origin();
  o.geojson = {file};
  auto r = import_campus(dir / "scene", o);
  ASSERT_TRUE(r.ok()) << r.error().message();
  EXPECT_EQ(r->buildings, 4u);
  EXPECT_EQ(r->parts, 1u);
  EXPECT_EQ(r->polygons, 6u);
  EXPECT_EQ(count(*r, "not a building"), 1u);
  EXPECT_TRUE(mentions(*r, "not a building", "'park'"));
  EXPECT_EQ(count(*r, "not a polygon"), 1u);
  EXPECT_TRUE(mentions(*r, "not a polygon", "'bench'"));
  // Exact triangles: courtyard 8 + 8 + 16, each plain box 2 + 2 + 8.
  EXPECT_EQ(r->triangles, 32u + 5 * 12u);

  // What the renderer will load: the .glb written into the scene folder.
  auto mesh = load_gltf_mesh(dir / "scene" / "buildings.glb");
  ASSERT_TRUE(mesh.ok()) << mesh.error().message();
  EXPECT_EQ(mesh->triangle_count(), r->triangles);
  EXPECT_TRUE(test::is_watertight(*mesh));
  EXPECT_TRUE(test::normals_follow_winding(*mesh));
  EXPECT_GT(test::signed_volume(*mesh), 0.0);
  EXPECT_NEAR(top_over(*mesh, 0, 0, 40, 40), 12.0f, 1e-3);
  EXPECT_NEAR(top_over(*mesh, 60, 0, 90, 10), 9.6f, 1e-3);       // 3 levels × 3.2 m
  EXPECT_NEAR(top_over(*mesh, -40, 0, -30, 10), 13.716f, 1e-3);  // 45 ft
  EXPECT_NEAR(top_over(*mesh, 0, 60, 10, 70), 10.0f, 1e-3);      // the default height
  // The courtyard is open: nothing stands at its centre.
  EXPECT_LT(top_over(*mesh, 19, 19, 21, 21), 0.0f);
  // The raised part's floor is at 4 m.
  float annex_low = 1e9f;
  for (const auto& v : mesh->vertices) {
    if (v.position.y < -20.5f) annex_low = std::min(annex_low, v.position.z);
  }
  EXPECT_NEAR(annex_low, 4.0f, 1e-4);

  // A complete scene that load_scene (the renderer's and walkthrough's loader) accepts.
  auto scene = load_scene(r->manifest);
  ASSERT_TRUE(scene.ok()) << scene.error().message();
  EXPECT_EQ(scene->buildings.triangle_count(), r->triangles);
  EXPECT_TRUE(scene->trees.empty());
  EXPECT_GT(scene->map.image.width, 0u);
}

TEST(GeoJsonImport, BadFeaturesAreSkippedByIdAndTheRestImported) {
  const auto dir = test::scratch_dir();
  const std::string bad_multi = R"({"type": "MultiPolygon", "coordinates": [[)" +
                                ring_json(square_enu(0, 50, 10)) + "], [" +
                                ring_json({{30, 50}, {40, 60}, {40, 50}, {30, 60}}) + "]]}";
  const auto file = test::write_text(
      dir / "bad.geojson",
      collection({
          feature("good", R"("building": "yes")", polygon({square_enu(0, 0, 10)})),
          feature("bowtie", R"("building": "yes")", polygon({{{20, 0}, {30, 10}, {30, 0}, {20, 10}}})),
          feature("sliver", R"("building": "yes")", polygon({{{40, 0}, {45, 0}, {50, 0}}})),
          feature("textcoords", R"("building": "yes")",
                  R"({"type": "Polygon", "coordinates": [[["a", "b"], [0, 0], [1, 1], ["a", "b"]]]})"),
          feature("faraway", R"("building": "yes")",
                  R"({"type": "Polygon", "coordinates": [[[0, 95], [1, 95], [1, 96], [0, 95]]]})"),
          feature("partly", R"("building": "yes")", bad_multi),
          feature("upside", R"("building": "yes", "height": 3, "min_height": 5)",
                  polygon({square_enu(60, 0, 10)})),
          R"({"type": "Feature", "properties": {"building": "yes"}})",
      }));
  auto o = options_with_origin();
  o.geojson = {file};
  auto r = import_campus(dir / "scene", o);
  ASSERT_TRUE(r.ok()) << r.error().message();
  EXPECT_EQ(r->buildings, 2u);  // good, and partly's first polygon
  EXPECT_EQ(r->triangles, 24u);
  EXPECT_TRUE(mentions(*r, "self-intersecting", "bad.geojson: feature 'bowtie'"));
  EXPECT_TRUE(mentions(*r, "degenerate", "'sliver'"));
  EXPECT_TRUE(mentions(*r, "invalid geometry", "'textcoords': position 0 is not [longitude, latitude]"));
  EXPECT_TRUE(mentions(*r, "invalid geometry", "'faraway'"));
  EXPECT_TRUE(mentions(*r, "self-intersecting", "'partly': polygon 2"));
  EXPECT_TRUE(mentions(*r, "invalid height", "'upside'"));
  EXPECT_TRUE(mentions(*r, "not a polygon", "feature '#8': has no geometry"));
  auto mesh = load_gltf_mesh(dir / "scene" / "buildings.glb");
  ASSERT_TRUE(mesh.ok());
  EXPECT_TRUE(test::is_watertight(*mesh));
}

TEST(GeoJsonImport, InvalidFilesAreErrorsNamingFileAndLine) {
  const auto dir = test::scratch_dir();
  auto o = options_with_origin();
  o.geojson = {
      test::write_text(dir / "broken.geojson",
                       "{\"type\": \"FeatureCollection\",\n \"features\": [\n  {\"type\": Feature}\n]}")};
  auto r = import_campus(dir / "scene", o);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message().find("broken.geojson"), std::string::npos) << r.error().message();
  EXPECT_NE(r.error().message().find("line 3"), std::string::npos) << r.error().message();
  EXPECT_FALSE(std::filesystem::exists(dir / "scene" / "scene.json"));

  o.geojson = {test::write_text(dir / "array.geojson", "[1, 2, 3]")};
  r = import_campus(dir / "scene", o);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message().find("not GeoJSON"), std::string::npos);

  o.geojson = {dir / "missing.geojson"};
  r = import_campus(dir / "scene", o);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message().find("missing.geojson: file does not exist"), std::string::npos);

  o.geojson = {test::write_text(
      dir / "parks.geojson",
      collection({feature("park", R"("leisure": "park")", polygon({square_enu(0, 0, 30)}))}))};
  r = import_campus(dir / "scene", o);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message().find("no building was imported"), std::string::npos);
}

TEST(OsmImport, WaysAndMultipolygonRelationsWithTheSameTagRules) {
  const auto dir = test::scratch_dir();
  const EnuFrame frame(test::kOrigin);
  std::string nodes;
  auto node = [&](int id, double x, double y) {
    const auto g = frame.to_geo({x, y, 0});
    char buf[128];
    std::snprintf(buf, sizeof buf, "  <node id=\"%d\" lat=\"%.10f\" lon=\"%.10f\"/>\n", id, g.lat_deg,
                  g.lon_deg);
    nodes += buf;
  };
  // Square way 1–4, relation outer 11–14 with inner 21–24, road 31–32.
  node(1, 0, 0), node(2, 10, 0), node(3, 10, 10), node(4, 0, 10);
  node(11, 30, 0), node(12, 70, 0), node(13, 70, 40), node(14, 30, 40);
  node(21, 40, 10), node(22, 60, 10), node(23, 60, 30), node(24, 40, 30);
  node(31, -20, -20), node(32, 90, -20);
  const std::string text =
      "<?xml version='1.0' encoding='UTF-8'?>\n<osm version=\"0.6\" generator=\"hand\">\n" + nodes +
      R"(  <node id="40" lat="38.9869" lon="-76.9426"><tag k="amenity" v="bench"/></node>
  <way id="100"><nd ref="1"/><nd ref="2"/><nd ref="3"/><nd ref="4"/><nd ref="1"/>
    <tag k="building" v="yes"/><tag k="building:levels" v="2"/><tag k="name" v="Hall &amp; Annex"/></way>
  <way id="101"><nd ref="11"/><nd ref="12"/><nd ref="13"/></way>
  <way id="102"><nd ref="13"/><nd ref="14"/><nd ref="11"/></way>
  <way id="103"><nd ref="21"/><nd ref="22"/><nd ref="23"/><nd ref="24"/><nd ref="21"/></way>
  <relation id="200"><member type="way" ref="101" role="outer"/><member type="way" ref="102" role="outer"/>
    <member type="way" ref="103" role="inner"/>
    <tag k="type" v="multipolygon"/><tag k="building" v="yes"/><tag k="height" v="15"/></relation>
  <way id="104"><nd ref="31"/><nd ref="32"/><tag k="highway" v="service"/></way>
  <way id="105"><nd ref="1"/><nd ref="2"/><nd ref="99"/><nd ref="1"/><tag k="building" v="yes"/></way>
  <way id="106"><nd ref="11"/><nd ref="12"/><nd ref="13"/><nd ref="11"/><tag k="landuse" v="grass"/></way>
</osm>
)";
  auto o = options_with_origin();
  o.osm = {test::write_text(dir / "campus.osm", text)};
  auto r = import_campus(dir / "scene", o);
  ASSERT_TRUE(r.ok()) << r.error().message();
  EXPECT_EQ(r->buildings, 2u);
  EXPECT_EQ(r->triangles, 12u + 32u);
  EXPECT_TRUE(mentions(*r, "missing nodes", "'way/105': node 99 is not in the file"));
  EXPECT_TRUE(mentions(*r, "not a polygon", "'way/104': open way"));
  EXPECT_TRUE(mentions(*r, "not a building", "'way/106'"));
  EXPECT_TRUE(mentions(*r, "not a polygon", "tagged node"));
  auto mesh = load_gltf_mesh(dir / "scene" / "buildings.glb");
  ASSERT_TRUE(mesh.ok());
  EXPECT_TRUE(test::is_watertight(*mesh));
  EXPECT_TRUE(test::normals_follow_winding(*mesh));
  EXPECT_NEAR(top_over(*mesh, 0, 0, 10, 10), 6.4f, 1e-3);
  EXPECT_NEAR(top_over(*mesh, 30, 0, 70, 40), 15.0f, 1e-3);
  EXPECT_LT(top_over(*mesh, 49, 19, 51, 21), 0.0f);  // the relation's inner ring is a courtyard
}

TEST(OsmImport, MalformedXmlNamesTheLine) {
  const auto dir = test::scratch_dir();
  auto o = options_with_origin();
  o.osm = {test::write_text(
      dir / "broken.osm",
      "<?xml version='1.0'?>\n<osm>\n<node id=\"1\" lat=\"1\" lon=\"2\"/>\n<way id=\"5>\n</osm>\n")};
  auto r = import_campus(dir / "scene", o);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message().find("broken.osm:4"), std::string::npos) << r.error().message();
  o.osm = {test::write_text(dir / "html.osm", "<html><body>not osm</body></html>")};
  r = import_campus(dir / "scene", o);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message().find("no <osm> element"), std::string::npos) << r.error().message();
}

TEST(GeoJsonImport, OlderGeoJsonWithAUtmCrsIsConverted) {
  const auto dir = test::scratch_dir();
  // A 10 m square in UTM 18N with a corner at (332012.345, 4317020.5); PROJ puts that corner at
  // 38.98607496433 N, −76.9395378187062 E (see cityjson_test.cpp), the origin here.
  const std::string text = R"({"type": "FeatureCollection",
    "crs": {"type": "name", "properties": {"name": "urn:ogc:def:crs:EPSG::32618"}},
    "features": [{"type": "Feature", "id": "utm", "properties": {"building": "yes"}, "geometry": {"type": "Polygon",
      "coordinates": [[[332012.345, 4317020.5], [332022.345, 4317020.5], [332022.345, 4317030.5],
                       [332012.345, 4317030.5], [332012.345, 4317020.5]]]}}]})";
  CampusImportOptions o;
  o.origin = GeoPoint{38.98607496433, -76.9395378187062, 0.0};
  o.map_pixels = 128;
  o.geojson = {test::write_text(dir / "utm.geojson", text)};
  auto r = import_campus(dir / "scene", o);
  ASSERT_TRUE(r.ok()) << r.error().message();
  auto mesh = load_gltf_mesh(dir / "scene" / "buildings.glb");
  ASSERT_TRUE(mesh.ok());
  float nearest = 1e9f;
  for (const auto& v : mesh->vertices) nearest = std::min(nearest, glm::length(glm::vec2(v.position)));
  EXPECT_LT(nearest, 0.05f);

  o.geojson = {test::write_text(dir / "merc.geojson", R"({"type": "FeatureCollection",
    "crs": {"type": "name", "properties": {"name": "EPSG:3857"}}, "features": []})")};
  auto merc = import_campus(dir / "scene2", o);
  ASSERT_FALSE(merc.ok());
  EXPECT_NE(merc.error().message().find("merc.geojson: crs"), std::string::npos) << merc.error().message();
  EXPECT_NE(merc.error().message().find("EPSG:3857 is not supported"), std::string::npos);
}
