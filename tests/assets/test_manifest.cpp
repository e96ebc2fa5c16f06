// @brief Scene manifest: every required field missing in turn, wrong types, ranges, paths, round trip.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "assets/scene/manifest.hpp"
#include "test_util.hpp"

namespace wifixr::assets {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

json valid_manifest() {
  return json::parse(R"({
    "format": "wifixr-scene", "version": 1, "name": "Test campus",
    "origin": { "lat_deg": 38.9869, "lon_deg": -76.9426, "height_m": 12.5 },
    "buildings": { "gltf": "models/buildings.glb" },
    "map": { "image": "map.png",
             "bounds": { "south_deg": 38.982, "west_deg": -76.948, "north_deg": 38.991, "east_deg": -76.937 } },
    "trees": { "csv": "trees.csv", "model": "tree.glb",
               "columns": { "lat": "Latitude", "lon": "Longitude", "height_m": "H", "crown_m": null, "rotation_deg": "Yaw" } },
    "sky": { "sun_azimuth_deg": 200, "sun_elevation_deg": 30,
             "cubemap": ["px.png", "nx.png", "py.png", "ny.png", "pz.png", "nz.png"] },
    "layers": "wifi.layers",
    "view": { "eye_enu_m": [1, -600, 300], "look_at_enu_m": [0, 0, 0], "fov_y_deg": 50 },
    "ptf": { "iso_dbm": -70 }
  })");
}

fs::path write_manifest_json(const fs::path& dir, const json& j, const std::string& name = "scene.json") {
  const fs::path p = dir / name;
  test::write_text(p, j.dump(2));
  return p;
}

const char* kRequired[] = {
    "/format",
    "/version",
    "/origin",
    "/origin/lat_deg",
    "/origin/lon_deg",
    "/origin/height_m",
    "/buildings",
    "/buildings/gltf",
    "/map",
    "/map/image",
    "/map/bounds",
    "/map/bounds/south_deg",
    "/map/bounds/west_deg",
    "/map/bounds/north_deg",
    "/map/bounds/east_deg",
    "/trees",
    "/trees/csv",
    "/trees/model",
};

std::string dotted(std::string pointer) {
  pointer.erase(0, 1);
  for (char& c : pointer) {
    if (c == '/') c = '.';
  }
  return pointer;
}

TEST(Manifest, ValidManifestParsesAndResolvesPathsAgainstItsFolder) {
  const fs::path dir = test::scratch_dir();
  auto m = load_manifest(write_manifest_json(dir, valid_manifest()));
  ASSERT_TRUE(m.ok()) << m.error().message();
  EXPECT_EQ(m->name, "Test campus");
  EXPECT_DOUBLE_EQ(m->origin.lat_deg, 38.9869);
  EXPECT_DOUBLE_EQ(m->origin.lon_deg, -76.9426);
  EXPECT_DOUBLE_EQ(m->origin.height_m, 12.5);
  EXPECT_EQ(m->buildings_gltf, (dir / "models" / "buildings.glb").lexically_normal());
  EXPECT_EQ(m->map_image, dir / "map.png");
  EXPECT_EQ(m->trees_csv, dir / "trees.csv");
  EXPECT_EQ(m->tree_model, dir / "tree.glb");
  EXPECT_DOUBLE_EQ(m->map_bounds.north_deg, 38.991);
  EXPECT_DOUBLE_EQ(m->map_bounds.west_deg, -76.948);
  EXPECT_EQ(m->tree_columns.lat, "Latitude");
  EXPECT_EQ(m->tree_columns.height_m, "H");
  EXPECT_EQ(m->tree_columns.crown_m, "");  // null: not in this inventory
  EXPECT_EQ(m->tree_columns.rotation_deg, "Yaw");
  ASSERT_TRUE(m->sky.cubemap.has_value());
  EXPECT_EQ((*m->sky.cubemap)[5], dir / "nz.png");
  EXPECT_DOUBLE_EQ(m->sky.sun_azimuth_deg, 200.0);
  ASSERT_TRUE(m->layers.has_value());
  EXPECT_EQ(*m->layers, dir / "wifi.layers");
  EXPECT_EQ(m->view.eye_enu_m, glm::dvec3(1, -600, 300));
  EXPECT_DOUBLE_EQ(m->view.fov_y_deg, 50.0);
  EXPECT_EQ(json::parse(m->ptf_json), json::parse(R"({"iso_dbm": -70})"));
}

TEST(Manifest, OptionalBlocksTakeDefaults) {
  const fs::path dir = test::scratch_dir();
  json j = valid_manifest();
  for (const char* k : {"name", "sky", "layers", "view", "ptf"}) j.erase(k);
  j["trees"].erase("columns");
  auto m = load_manifest(write_manifest_json(dir, j));
  ASSERT_TRUE(m.ok()) << m.error().message();
  EXPECT_EQ(m->tree_columns.lat, "lat");
  EXPECT_EQ(m->tree_columns.crown_m, "crown_m");
  EXPECT_FALSE(m->sky.cubemap.has_value());
  EXPECT_FALSE(m->layers.has_value());
  EXPECT_EQ(m->ptf_json, "{}");
  EXPECT_FALSE(m->name.empty());
}

TEST(Manifest, EveryRequiredFieldMissingIsNamed) {
  const fs::path dir = test::scratch_dir();
  for (const char* pointer : kRequired) {
    json j = valid_manifest();
    const json::json_pointer ptr(pointer);
    j[ptr.parent_pointer()].erase(ptr.back());
    const fs::path file = write_manifest_json(dir, j);
    auto m = load_manifest(file);
    ASSERT_FALSE(m.ok()) << "manifest without " << pointer << " was accepted";
    const std::string msg = m.error().message();
    EXPECT_NE(msg.find(file.string()), std::string::npos) << msg;
    EXPECT_NE(msg.find(": " + dotted(pointer) + ": required field missing"), std::string::npos) << msg;
  }
}

TEST(Manifest, NullRequiredFieldCountsAsMissing) {
  const fs::path dir = test::scratch_dir();
  json j = valid_manifest();
  j["map"]["image"] = nullptr;
  auto m = load_manifest(write_manifest_json(dir, j));
  ASSERT_FALSE(m.ok());
  EXPECT_NE(m.error().message().find("map.image: required field missing"), std::string::npos)
      << m.error().message();
}

struct WrongType {
  const char* pointer;
  json value;
  const char* expected;  // substring of the message
};

// The valid manifest with one field set to each case's value is refused with its message.
template <std::size_t N>
void expect_each_rejected(const fs::path& dir, const WrongType (&cases)[N]) {
  for (const auto& c : cases) {
    json j = valid_manifest();
    j[json::json_pointer(c.pointer)] = c.value;
    auto m = load_manifest(write_manifest_json(dir, j));
    ASSERT_FALSE(m.ok()) << c.pointer << " = " << c.value.dump() << " was accepted";
    EXPECT_NE(m.error().message().find(c.expected), std::string::npos) << m.error().message();
  }
}

TEST(Manifest, WrongTypeNamesTheFieldAndTheTypes) {
  const fs::path dir = test::scratch_dir();
  const WrongType cases[] = {
      {"/origin/lat_deg", "38.98", "origin.lat_deg: expected a number, got string"},
      {"/origin/height_m", true, "origin.height_m: expected a number, got boolean"},
      {"/version", "1", "version: expected an integer, got string"},
      {"/version", 1.5, "version: expected an integer, got number"},
      {"/format", 3, "format: expected a string, got number"},
      {"/buildings/gltf", json::array({"a.glb"}), "buildings.gltf: expected a string, got array"},
      {"/map/bounds", json::array(), "map.bounds: expected an object, got array"},
      {"/map/bounds/east_deg", "east", "map.bounds.east_deg: expected a number, got string"},
      {"/trees", "trees.csv", "trees: expected an object, got string"},
      {"/trees/columns/lat", 1, "trees.columns.lat: expected a string, got number"},
      {"/sky/sun_elevation_deg", "high", "sky.sun_elevation_deg: expected a number, got string"},
      {"/sky/cubemap", "sky.png", "sky.cubemap: expected null or an array of 6"},
      {"/sky/cubemap/2", 7, "sky.cubemap[2]: expected a non-empty path string, got number"},
      {"/view/eye_enu_m", json::array({1, 2}), "view.eye_enu_m: expected an array of 3 numbers"},
      {"/view/look_at_enu_m/1", "y", "view.look_at_enu_m[1]: expected a number, got string"},
      {"/view/fov_y_deg", json::object(), "view.fov_y_deg: expected a number, got object"},
      {"/layers", 5, "layers: expected a string, got number"},
      {"/ptf", json::array(), "ptf: expected an object, got array"},
  };
  expect_each_rejected(dir, cases);
}

TEST(Manifest, BadValuesAreRejectedWithTheField) {
  const fs::path dir = test::scratch_dir();
  const WrongType cases[] = {
      {"/origin/lat_deg", 91.0, "origin.lat_deg: value 91.0 out of range [-90, 90]"},
      {"/origin/lon_deg", -181, "origin.lon_deg: value -181 out of range"},
      {"/map/bounds/north_deg", 38.0, "map.bounds.north_deg: must be greater than south_deg"},
      {"/map/bounds/east_deg", -77.0, "map.bounds.east_deg: must be greater than west_deg"},
      {"/view/fov_y_deg", 0, "view.fov_y_deg: value 0 out of range"},
      {"/view/look_at_enu_m", json::array({1, -600, 300}), "view.look_at_enu_m: must differ from eye_enu_m"},
      {"/format", "gltf-scene", "format: expected \"wifixr-scene\""},
      {"/version", 2, "version: unsupported version 2"},
      {"/buildings/gltf", "", "buildings.gltf: must not be empty"},
      {"/buildings/glft", "typo.glb", "buildings.glft: unknown field"},
      {"/bulidings", json::object(), "bulidings: unknown field"},
  };
  expect_each_rejected(dir, cases);
}

TEST(Manifest, InvalidJsonGivesLineAndColumn) {
  const fs::path dir = test::scratch_dir();
  const fs::path p = dir / "scene.json";
  test::write_text(p, "{\n  \"format\": \"wifixr-scene\",\n  \"version\": 1,,\n}\n");
  auto m = load_manifest(p);
  ASSERT_FALSE(m.ok());
  EXPECT_NE(m.error().message().find(p.string() + ": not valid JSON"), std::string::npos)
      << m.error().message();
  EXPECT_NE(m.error().message().find("line 3"), std::string::npos) << m.error().message();
}

TEST(Manifest, DeepNestingAndSpecialFilesAreRefusedBeforeParsing) {
  const fs::path dir = test::scratch_dir();
  const fs::path p = dir / "scene.json";
  test::write_text(
      p, "{\"format\": \"wifixr-scene\", \"x\": " + std::string(300, '[') + std::string(300, ']') + "}");
  auto deep = load_manifest(p);
  ASSERT_FALSE(deep.ok());
  EXPECT_EQ(deep.error().message(), p.string() + ": JSON nested deeper than 256 levels");
  // Brackets inside a string are text, not nesting: the parser then sees valid JSON.
  test::write_text(p, "{\"format\": \"wifixr-scene\", \"x\": \"" + std::string(300, '[') + "\\\"\"}");
  auto shallow = load_manifest(p);
  ASSERT_FALSE(shallow.ok());
  EXPECT_EQ(shallow.error().message().find("nested"), std::string::npos) << shallow.error().message();
  auto folder = load_manifest(dir);
  ASSERT_FALSE(folder.ok());
  EXPECT_EQ(folder.error().message(),
            dir.string() + ": not a regular file (a directory); expected a scene manifest");
  auto zero = load_manifest("/dev/zero");
  ASSERT_FALSE(zero.ok());
  EXPECT_EQ(zero.error().message(),
            "/dev/zero: not a regular file (a character device); expected a scene manifest");
}

TEST(Manifest, NumberOutOfRangeIsAnErrorNamingTheFile) {
  const fs::path dir = test::scratch_dir();
  const fs::path p = dir / "scene.json";
  test::write_text(p, "{\"format\": \"wifixr-scene\", \"version\": 1e999}\n");
  auto m = load_manifest(p);
  ASSERT_FALSE(m.ok());
  EXPECT_NE(m.error().message().find(p.string() + ": not valid JSON"), std::string::npos)
      << m.error().message();
}

TEST(Manifest, TopLevelNotAnObject) {
  const fs::path dir = test::scratch_dir();
  const fs::path p = dir / "scene.json";
  test::write_text(p, "[1, 2, 3]");
  auto m = load_manifest(p);
  ASSERT_FALSE(m.ok());
  EXPECT_NE(m.error().message().find("expected a JSON object at the top level, got array"),
            std::string::npos);
}

TEST(Manifest, MissingFileIsNamed) {
  const fs::path p = test::scratch_dir() / "nope.json";
  auto m = load_manifest(p);
  ASSERT_FALSE(m.ok());
  EXPECT_EQ(m.error().where, p.string());
  EXPECT_NE(m.error().reason.find("does not exist"), std::string::npos);
}

TEST(Manifest, WriteThenLoadGivesTheSameManifest) {
  const fs::path dir = test::scratch_dir();
  auto a = load_manifest(write_manifest_json(dir, valid_manifest(), "in.json"));
  ASSERT_TRUE(a.ok()) << a.error().message();
  const fs::path out = dir / "out.json";
  ASSERT_TRUE(write_manifest(out, *a).ok());
  const std::string text = test::read_text(out);
  EXPECT_NE(text.find("\"models/buildings.glb\""), std::string::npos) << "paths must be written relative";
  auto b = load_manifest(out);
  ASSERT_TRUE(b.ok()) << b.error().message();
  EXPECT_EQ(b->name, a->name);
  EXPECT_EQ(b->buildings_gltf, a->buildings_gltf);
  EXPECT_EQ(b->map_image, a->map_image);
  EXPECT_EQ(b->trees_csv, a->trees_csv);
  EXPECT_EQ(b->tree_model, a->tree_model);
  EXPECT_EQ(b->tree_columns.crown_m, a->tree_columns.crown_m);
  EXPECT_EQ(b->tree_columns.rotation_deg, a->tree_columns.rotation_deg);
  EXPECT_EQ(b->sky.cubemap, a->sky.cubemap);
  EXPECT_EQ(b->layers, a->layers);
  EXPECT_DOUBLE_EQ(b->map_bounds.east_deg, a->map_bounds.east_deg);
  EXPECT_DOUBLE_EQ(b->origin.height_m, a->origin.height_m);
  EXPECT_EQ(b->view.eye_enu_m, a->view.eye_enu_m);
  EXPECT_EQ(json::parse(b->ptf_json), json::parse(a->ptf_json));
}

}  // namespace
}  // namespace wifixr::assets
