// @brief load_scene: a whole campus loads; any bad file fails the load with that file and the reason.
#include <gtest/gtest.h>

#include <glm/geometric.hpp>
#include <nlohmann/json.hpp>

#include "assets/scene/scene.hpp"
#include "test_util.hpp"

namespace wifixr::assets {
namespace {

namespace fs = std::filesystem;

/// A private copy of the generated campus that a test may break.
fs::path copy_campus() {
  const fs::path src = test::seed1_campus().parent_path();
  const fs::path dst = test::scratch_dir() / "campus";
  fs::copy(src, dst, fs::copy_options::recursive);
  return dst;
}

TEST(Scene, GeneratedCampusLoads) {
  ASSERT_FALSE(test::seed1_campus().empty());
  auto scene = load_scene(test::seed1_campus());
  ASSERT_TRUE(scene.ok()) << scene.error().message();
  EXPECT_GT(scene->buildings.triangle_count(), 0u);
  EXPECT_GT(scene->tree_model.triangle_count(), 0u);
  EXPECT_FALSE(scene->trees.empty());
  EXPECT_FALSE(scene->sky_cubemap.has_value());
  EXPECT_DOUBLE_EQ(scene->frame.origin().lat_deg, 38.9869);
}

TEST(Scene, MapQuadCornersComeFromTheBounds) {
  auto scene = load_scene(test::seed1_campus());
  ASSERT_TRUE(scene.ok()) << scene.error().message();
  const auto& c = scene->map.corners_enu_m;  // SW, SE, NE, NW
  EXPECT_LT(c[0].x, c[1].x);
  EXPECT_LT(c[0].y, c[3].y);
  EXPECT_NEAR(c[2].x, c[1].x, 0.1f);
  EXPECT_NEAR(c[2].y, c[3].y, 0.1f);
  for (const auto& p : c) EXPECT_EQ(p.z, 0.0f);
  // The generated map spans the 1 km square centred on the origin.
  EXPECT_NEAR(c[0].x, -500.0f, 0.5f);
  EXPECT_NEAR(c[0].y, -500.0f, 0.5f);
  EXPECT_NEAR(c[2].x, 500.0f, 0.5f);
  EXPECT_NEAR(c[2].y, 500.0f, 0.5f);
}

TEST(Scene, CorruptBuildingsFailTheLoad) {
  const fs::path dir = copy_campus();
  test::write_text(dir / "buildings.glb", "glTF\x02\x00\x00\x00garbage");
  auto scene = load_scene(dir / "scene.json");
  ASSERT_FALSE(scene.ok());
  EXPECT_NE(scene.error().message().find("buildings.glb"), std::string::npos) << scene.error().message();
}

TEST(Scene, MissingTreeModelFailsTheLoad) {
  const fs::path dir = copy_campus();
  fs::remove(dir / "tree.glb");
  auto scene = load_scene(dir / "scene.json");
  ASSERT_FALSE(scene.ok());
  EXPECT_NE(scene.error().message().find("tree.glb"), std::string::npos);
  EXPECT_NE(scene.error().message().find("does not exist"), std::string::npos);
}

TEST(Scene, MapThatDoesNotDecodeFailsTheLoad) {
  const fs::path dir = copy_campus();
  test::write_text(dir / "map.png", "\x89PNG\r\n\x1a\n but then nothing");
  auto scene = load_scene(dir / "scene.json");
  ASSERT_FALSE(scene.ok());
  EXPECT_NE(scene.error().message().find("map.png"), std::string::npos);
  EXPECT_NE(scene.error().message().find("does not decode"), std::string::npos) << scene.error().message();
}

TEST(Scene, GarbageTreeRowsFailTheLoadListingTheirLines) {
  const fs::path dir = copy_campus();
  std::string csv = test::read_text(dir / "trees.csv");
  std::size_t lines = 0;
  for (char ch : csv) lines += ch == '\n';
  csv += "9001,oak,xx,-76.94,10,5,0\n9002,oak,38.98,-76.94,-1,5,0\n";
  test::write_text(dir / "trees.csv", csv);
  auto scene = load_scene(dir / "scene.json");
  ASSERT_FALSE(scene.ok());
  const std::string msg = scene.error().message();
  EXPECT_NE(msg.find("trees.csv"), std::string::npos) << msg;
  EXPECT_NE(msg.find("2 of"), std::string::npos) << msg;
  EXPECT_NE(msg.find("line " + std::to_string(lines + 1) + ": lat"), std::string::npos) << msg;
  EXPECT_NE(msg.find("line " + std::to_string(lines + 2) + ": height_m"), std::string::npos) << msg;
}

TEST(Scene, ManifestWithWrongTypeFailsTheLoad) {
  const fs::path dir = copy_campus();
  auto j = nlohmann::json::parse(test::read_text(dir / "scene.json"));
  j["origin"]["lon_deg"] = "west";
  test::write_text(dir / "scene.json", j.dump());
  auto scene = load_scene(dir / "scene.json");
  ASSERT_FALSE(scene.ok());
  EXPECT_NE(scene.error().message().find("origin.lon_deg: expected a number, got string"), std::string::npos)
      << scene.error().message();
}

TEST(Scene, CubemapFacesAreLoadedWhenNamed) {
  const fs::path dir = copy_campus();
  Rgba8Image face;
  face.width = face.height = 4;
  face.pixels.assign(4 * 4 * 4, 128);
  auto j = nlohmann::json::parse(test::read_text(dir / "scene.json"));
  j["sky"]["cubemap"] = nlohmann::json::array();
  for (int i = 0; i < 6; ++i) {
    const std::string name = "face" + std::to_string(i) + ".png";
    ASSERT_TRUE(write_png(dir / name, face).ok());
    j["sky"]["cubemap"].push_back(name);
  }
  test::write_text(dir / "scene.json", j.dump());
  auto scene = load_scene(dir / "scene.json");
  ASSERT_TRUE(scene.ok()) << scene.error().message();
  ASSERT_TRUE(scene->sky_cubemap.has_value());
  EXPECT_EQ((*scene->sky_cubemap)[5].width, 4u);

  Rgba8Image wide = face;
  wide.width = 8;
  wide.pixels.assign(8 * 4 * 4, 128);
  ASSERT_TRUE(write_png(dir / "face3.png", wide).ok());
  auto bad = load_scene(dir / "scene.json");
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().message().find("face3.png: cubemap face is not square"), std::string::npos);
}

}  // namespace
}  // namespace wifixr::assets
