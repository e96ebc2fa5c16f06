// @brief Golden image of an imported campus (tests/import/data: GeoJSON footprints with a
// courtyard, a two-wing MultiPolygon, a raised tower part; a DBH-only tree inventory) drawn by
// the same scene passes as any campus.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "assets/import/campus_import.hpp"
#include "assets/scene/scene.hpp"
#include "golden_image.hpp"
#include "render/frame_ring.hpp"
#include "render/render_target.hpp"
#include "render/scene_renderer.hpp"
#include "vulkan_fixture.hpp"

using namespace wifixr;

namespace {

class ImportGolden : public test::VulkanTest {};

}  // namespace

TEST_F(ImportGolden, SmallImportedCampus) {
  const std::filesystem::path data = std::filesystem::path(WIFIXR_SOURCE_DIR) / "tests/import/data";
  const auto dir =
      std::filesystem::path(WIFIXR_TEST_OUTPUT_DIR) / ("import-golden-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  assets::CampusImportOptions o;
  o.geojson = {data / "small_campus.geojson"};
  o.trees = data / "small_trees.csv";
  o.tree_options.dbh = "dbh_cm";
  o.tree_options.species = "common_name";
  o.origin = assets::GeoPoint{38.9869, -76.9426, 0.0};
  o.map_pixels = 512;
  auto imported = assets::import_campus(dir, o);
  ASSERT_TRUE(imported.ok()) << imported.error().message();
  EXPECT_EQ(imported->buildings, 5u);
  EXPECT_EQ(imported->parts, 1u);
  EXPECT_EQ(imported->trees, 20u);
  auto scene = assets::load_scene(imported->manifest);
  ASSERT_TRUE(scene.ok()) << scene.error().message();

  constexpr std::uint32_t kWidth = 384, kHeight = 288;
  render::SceneRenderer renderer(ctx(), *scene);
  render::OffscreenTarget target(ctx(), {kWidth, kHeight});
  render::FrameRing frames(ctx());
  // From the south-west, high enough to see into the library's courtyard.
  const auto view = render::look_at_view({-130, -190, 150}, {-5, -5, 0},
                                         render::symmetric_fov(50.0f, float(kWidth) / float(kHeight)));
  render::render_once(frames, renderer, view, target.ref(), {});
  EXPECT_TRUE(
      test::matches_golden(target.read_color(), "import_small_campus", test::ImageTolerance{4, 0.003}));
  std::filesystem::remove_all(dir);
}
