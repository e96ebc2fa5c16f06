// @brief CityJSON: transform and UTM coordinates land in the ENU frame; CRS support; bad input.
#include <gtest/gtest.h>

#include <algorithm>

#include "assets/import/campus_import.hpp"
#include "assets/import/cityjson.hpp"
#include "assets/scene/gltf_mesh.hpp"
#include "import_test_util.hpp"
#include "mesh_checks.hpp"

using namespace wifixr;
using namespace wifixr::assets;

namespace {

// Reference values from PROJ, independent of GeographicLib:
//   echo "332000 4317000" | gdaltransform -s_srs EPSG:32618 -t_srs "+proj=longlat +datum=WGS84"
//   → -76.9396752341368 38.9858879683458
//   echo "332012.345 4317020.5" | ... → -76.9395378187062 38.98607496433
const GeoPoint kUtmOrigin{38.9858879683458, -76.9396752341368, 0.0};
const GeoPoint kUtmVertex{38.98607496433, -76.9395378187062, 0.0};

// A 10 m × 10 m × 6 m box as a LoD1 Solid (plus a LoD0 footprint that must be ignored), in
// millimetre integers with translate (332000, 4317000, 50). Vertex 8 is (12345, 20500, 3000):
// UTM (332012.345, 4317020.5), 3 m above the lowest vertex.
std::string box_cityjson(const std::string& crs, bool break_index) {
  const std::string roof_ring = break_index ? "[4, 5, 6, 77]" : "[4, 5, 6, 7]";
  return R"({"type": "CityJSON", "version": "1.1",
  "metadata": {"referenceSystem": ")" +
         crs + R"("},
  "transform": {"scale": [0.001, 0.001, 0.001], "translate": [332000.0, 4317000.0, 50.0]},
  "CityObjects": {
    "hall": {"type": "Building", "attributes": {"name": "hall"}, "geometry": [
      {"type": "MultiSurface", "lod": "0", "boundaries": [[[0, 3, 2, 1]]]},
      {"type": "Solid", "lod": "1.2", "boundaries": [[
        [[0, 3, 2, 1]], )" +
         "[" + roof_ring + R"(],
        [[0, 1, 5, 4]], [[1, 2, 6, 5]], [[2, 3, 7, 6]], [[3, 0, 4, 7]]]]}]},
    "mast": {"type": "BuildingPart", "geometry": [
      {"type": "MultiSurface", "lod": 2, "boundaries": [[[8, 9, 10]]]}]},
    "oak": {"type": "SolitaryVegetationObject", "geometry": []}
  },
  "vertices": [[0, 0, 0], [10000, 0, 0], [10000, 10000, 0], [0, 10000, 0],
               [0, 0, 6000], [10000, 0, 6000], [10000, 10000, 6000], [0, 10000, 6000],
               [12345, 20500, 3000], [13345, 20500, 3000], [12345, 21500, 3000]]
})";
}

}  // namespace

TEST(Crs, SupportedSpellingsAndClearRejections) {
  for (const char* s :
       {"EPSG:32618", "urn:ogc:def:crs:EPSG::32618", "https://www.opengis.net/def/crs/EPSG/0/32618",
        "http://www.opengis.net/def/crs/EPSG/0/32618", "urn:ogc:def:crs:EPSG:4.10:32618"}) {
    auto c = Crs::parse(s);
    ASSERT_TRUE(c.ok()) << s << ": " << c.error().message();
    EXPECT_EQ(c->epsg(), 32618);
  }
  EXPECT_EQ(Crs::parse("EPSG:4979")->name(), "EPSG:4979 (WGS 84 3-D)");
  auto rd = Crs::parse("https://www.opengis.net/def/crs/EPSG/0/7415");
  ASSERT_FALSE(rd.ok());
  EXPECT_NE(rd.error().message().find("EPSG:7415 is not supported"), std::string::npos)
      << rd.error().message();
  EXPECT_NE(rd.error().message().find("32601"), std::string::npos);  // lists what is supported
  EXPECT_FALSE(Crs::parse("+proj=merc").ok());

  // South zone and ETRS89 against PROJ:
  //   echo "500000 6000000" | gdaltransform -s_srs EPSG:32733 ... → 15 -36.1447180988178
  //   echo "400000 5700000" | gdaltransform -s_srs EPSG:25832 ... → 7.56112320558361 51.4423523174867
  auto south = Crs::parse("EPSG:32733")->to_geodetic(500000, 6000000, 0);
  ASSERT_TRUE(south.ok());
  EXPECT_NEAR(south->lat_deg, -36.1447180988178, 1e-8);
  EXPECT_NEAR(south->lon_deg, 15.0, 1e-8);
  auto etrs = Crs::parse("EPSG:25832")->to_geodetic(400000, 5700000, 0);
  ASSERT_TRUE(etrs.ok());
  EXPECT_NEAR(etrs->lat_deg, 51.4423523174867, 1e-8);
  EXPECT_NEAR(etrs->lon_deg, 7.56112320558361, 1e-8);
  auto round = Crs::parse("EPSG:32618")->from_geodetic(kUtmVertex);
  ASSERT_TRUE(round.ok());
  EXPECT_NEAR(round->x, 332012.345, 1e-3);
  EXPECT_NEAR(round->y, 4317020.5, 1e-3);
}

TEST(CityJson, TransformAndUtmPutAVertexAtItsEnuPositionWithin5cm) {
  auto model =
      parse_cityjson("box.city.json", box_cityjson("https://www.opengis.net/def/crs/EPSG/0/32618", false));
  ASSERT_TRUE(model.ok()) << model.error().message();
  EXPECT_EQ(model->crs.epsg(), 32618);
  EXPECT_EQ(model->buildings.size(), 2u);
  EXPECT_EQ(model->buildings[0].lod, "1.2");  // the highest LoD, not the footprint
  EXPECT_EQ(model->buildings[0].surfaces.size(), 6u);
  EXPECT_DOUBLE_EQ(lowest_building_z(*model), 50.0);
  ASSERT_EQ(model->skipped.size(), 1u);  // the tree
  EXPECT_EQ(model->skipped[0].category, "not a building");

  const EnuFrame frame(kUtmOrigin);
  Mesh mesh;
  std::vector<Skipped> skipped;
  const CityMeshStats st = append_cityjson_mesh(*model, frame, 50.0, "box.city.json", mesh, skipped);
  EXPECT_TRUE(skipped.empty());
  EXPECT_EQ(st.buildings, 1u);
  EXPECT_EQ(st.parts, 1u);
  EXPECT_EQ(st.triangles, 12u + 1u);
  const glm::dvec3 expected = frame.to_enu({kUtmVertex.lat_deg, kUtmVertex.lon_deg, 3.0});
  // It is about 12 m east and 21 m north (UTM grid, slightly rotated from true north here).
  EXPECT_NEAR(expected.x, 11.9, 0.5);
  EXPECT_NEAR(expected.y, 20.6, 0.5);
  double best = 1e9;
  for (const auto& v : mesh.vertices) best = std::min(best, glm::length(glm::dvec3(v.position) - expected));
  EXPECT_LT(best, 0.05) << "nearest vertex is " << best << " m from the expected ENU position";
  // The UTM origin itself is the ENU origin on the ground.
  double at_origin = 1e9;
  for (const auto& v : mesh.vertices) at_origin = std::min(at_origin, double(glm::length(v.position)));
  EXPECT_LT(at_origin, 0.05);

  // The Solid is closed and outward (surfaces wound counter-clockwise from outside).
  Mesh only_hall;
  CityJsonModel hall = *model;
  hall.buildings.resize(1);
  append_cityjson_mesh(hall, frame, 50.0, "box", only_hall, skipped);
  EXPECT_TRUE(test::is_watertight(only_hall));
  EXPECT_TRUE(test::normals_follow_winding(only_hall));
  EXPECT_NEAR(test::signed_volume(only_hall), 600.0, 1.0);  // 10 × 10 × 6 m (UTM scale ≈ 1)
}

TEST(CityJson, MissingVerticesSkipTheObjectAndUnsupportedCrsIsAnError) {
  auto model = parse_cityjson("holes.city.json", box_cityjson("EPSG:32618", true));
  ASSERT_TRUE(model.ok()) << model.error().message();
  ASSERT_EQ(model->buildings.size(), 1u);  // the mast survives
  EXPECT_EQ(model->buildings[0].id, "mast");
  const auto it = std::find_if(model->skipped.begin(), model->skipped.end(),
                               [](const Skipped& s) { return s.category == "missing vertices"; });
  ASSERT_NE(it, model->skipped.end());
  EXPECT_NE(it->message.find("holes.city.json: CityObject 'hall': missing vertex: index 77"),
            std::string::npos)
      << it->message;
  EXPECT_NE(it->message.find("11 vertices"), std::string::npos);

  auto rd = parse_cityjson("rd.city.json", box_cityjson("urn:ogc:def:crs:EPSG::7415", false));
  ASSERT_FALSE(rd.ok());
  EXPECT_NE(rd.error().message().find("rd.city.json: metadata.referenceSystem"), std::string::npos)
      << rd.error().message();
  EXPECT_NE(rd.error().message().find("not supported"), std::string::npos);
  // The user can say what the CRS is when the file does not.
  auto overridden = parse_cityjson("rd.city.json", box_cityjson("urn:ogc:def:crs:EPSG::7415", false),
                                   Crs::parse("EPSG:32618").value());
  EXPECT_TRUE(overridden.ok());

  auto not_city = parse_cityjson("x.json", R"({"type": "FeatureCollection"})");
  ASSERT_FALSE(not_city.ok());
  EXPECT_NE(not_city.error().message().find("not CityJSON"), std::string::npos);
  auto bad_transform =
      parse_cityjson("t.json", R"({"type": "CityJSON", "metadata": {"referenceSystem": "EPSG:4979"},
    "transform": {"scale": [1, 1]}, "CityObjects": {}, "vertices": []})");
  ASSERT_FALSE(bad_transform.ok());
  EXPECT_NE(bad_transform.error().message().find("transform.scale"), std::string::npos);
}

TEST(CityJson, ImportCampusWithCityJsonAndDerivedOrigin) {
  const auto dir = test::scratch_dir();
  CampusImportOptions o;
  o.cityjson = {test::write_text(dir / "box.city.json", box_cityjson("EPSG:32618", false))};
  o.map_pixels = 128;
  auto r = import_campus(dir / "scene", o);
  ASSERT_TRUE(r.ok()) << r.error().message();
  EXPECT_EQ(r->city_buildings, 1u);
  EXPECT_EQ(r->city_parts, 1u);
  EXPECT_EQ(r->triangles, 13u);
  // The origin is the centre of the buildings' extent: between the box and the mast.
  EXPECT_GT(r->origin.lat_deg, kUtmOrigin.lat_deg);
  EXPECT_LT(r->origin.lat_deg, kUtmVertex.lat_deg + 1e-4);
  auto mesh = load_gltf_mesh(dir / "scene" / "buildings.glb");
  ASSERT_TRUE(mesh.ok());
  EXPECT_NEAR(mesh->bounds.min.z, 0.0f, 0.01f);  // the lowest vertex is on the ground
  EXPECT_NEAR(mesh->bounds.max.z, 6.0f, 0.01f);
}

// Seen in a real campus model: `metadata` written as an array holding the one metadata object.
// The CRS inside it is used; an array of several entries or of something else is refused with a
// message that says what was found.
TEST(CityJson, MetadataAsAOneObjectArrayGivesItsCrs) {
  const std::string plain = box_cityjson("EPSG:32618", false);
  const std::string object = R"("metadata": {"referenceSystem": "EPSG:32618"})";
  ASSERT_NE(plain.find(object), std::string::npos);
  auto with_metadata = [&](const std::string& metadata) {
    std::string text = plain;
    text.replace(text.find(object), object.size(), "\"metadata\": " + metadata);
    return text;
  };

  auto one = parse_cityjson("campus.city.json", with_metadata(R"([{"referenceSystem": "EPSG:32618"}])"));
  ASSERT_TRUE(one.ok()) << one.error().message();
  EXPECT_EQ(one->crs.epsg(), 32618);
  EXPECT_EQ(one->buildings.size(), 2u);

  auto two = parse_cityjson("two.city.json", with_metadata(R"([{"referenceSystem": "EPSG:32618"}, {}])"));
  ASSERT_FALSE(two.ok());
  EXPECT_NE(two.error().message().find("two.city.json: metadata"), std::string::npos)
      << two.error().message();
  EXPECT_NE(two.error().message().find("array of 2"), std::string::npos) << two.error().message();

  auto strings = parse_cityjson("str.city.json", with_metadata(R"(["EPSG:32618"])"));
  ASSERT_FALSE(strings.ok());
  EXPECT_NE(strings.error().message().find("str.city.json: metadata[0]"), std::string::npos)
      << strings.error().message();
  EXPECT_NE(strings.error().message().find("not an object"), std::string::npos) << strings.error().message();

  auto empty = parse_cityjson("empty.city.json", with_metadata("[]"));
  ASSERT_FALSE(empty.ok());
  EXPECT_NE(empty.error().message().find("empty.city.json: metadata"), std::string::npos)
      << empty.error().message();

  // With the CRS given on the command line the metadata is not needed, whatever its shape.
  auto overridden =
      parse_cityjson("two.city.json", with_metadata(R"([{}, {}])"), Crs::parse("EPSG:32618").value());
  EXPECT_TRUE(overridden.ok());
}
