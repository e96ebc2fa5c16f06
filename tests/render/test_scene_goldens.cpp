// @brief Golden images of the scene passes (paper Fig. 1 a–d) on the generated default campus.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>

#include "assets/scene/scene.hpp"
#include "generated_campus.hpp"
#include "golden_image.hpp"
#include "render/frame_ring.hpp"
#include "render/render_target.hpp"
#include "render/scene_renderer.hpp"
#include "vulkan_fixture.hpp"

using namespace wifixr;

namespace {

class SceneGoldens : public test::VulkanTest {
 protected:
  static void SetUpTestSuite() {
    campus_ = new test::GeneratedCampus("golden-campus");
    scene_ = campus_->scene();
  }
  static void TearDownTestSuite() {
    delete campus_;
    campus_ = nullptr;
    scene_ = nullptr;
  }
  void SetUp() override {
    test::VulkanTest::SetUp();
    ASSERT_NE(scene_, nullptr) << "the default campus did not generate or load";
  }

  // A fixed oblique overview from the south-west, 300 m up, over the campus centre.
  assets::Rgba8Image render(const render::ScenePasses& passes, glm::vec3 eye = {-420, -520, 300},
                            glm::vec3 target_enu = {0, 0, 0}, bool cull_trees = true,
                            render::SceneStats* stats = nullptr) {
    render::SceneRenderer renderer(ctx(), *scene_);
    renderer.set_tree_culling(cull_trees);
    render::OffscreenTarget target(ctx(), {kWidth, kHeight});
    render::FrameRing frames(ctx());
    const auto view =
        render::look_at_view(eye, target_enu, render::symmetric_fov(55.0f, float(kWidth) / float(kHeight)));
    render::render_once(frames, renderer, view, target.ref(), passes);
    if (stats) *stats = renderer.last_stats();
    return target.read_color();
  }

  static constexpr std::uint32_t kWidth = 384, kHeight = 288;
  static test::GeneratedCampus* campus_;
  static const assets::Scene* scene_;
};
test::GeneratedCampus* SceneGoldens::campus_ = nullptr;
const assets::Scene* SceneGoldens::scene_ = nullptr;

// Lavapipe is deterministic for a given build; the tolerance absorbs LLVM codegen differences
// between Mesa point releases (rounding of the last bit in lighting, mip selection).
const test::ImageTolerance kTolerance{4, 0.003};

}  // namespace

// The sky from the ground, facing the sun (azimuth and elevation from the manifest) with the
// horizon in view: gradient, sun disc and glow.
TEST_F(SceneGoldens, SkyOnly) {
  const double az = glm::radians(scene_->manifest.sky.sun_azimuth_deg);
  const double el = glm::radians(scene_->manifest.sky.sun_elevation_deg - 15.0);
  const glm::vec3 eye(0, 0, 2);
  const glm::vec3 ahead =
      eye + 100.0f * glm::vec3(std::sin(az) * std::cos(el), std::cos(az) * std::cos(el), std::sin(el));
  EXPECT_TRUE(test::matches_golden(render({true, false, false, false}, eye, ahead), "scene_sky", kTolerance));
}
TEST_F(SceneGoldens, BuildingsOnly) {
  EXPECT_TRUE(test::matches_golden(render({false, true, false, false}), "scene_buildings", kTolerance));
}
TEST_F(SceneGoldens, MapOnly) {
  EXPECT_TRUE(test::matches_golden(render({false, false, true, false}), "scene_map", kTolerance));
}
TEST_F(SceneGoldens, TreesOnly) {
  EXPECT_TRUE(test::matches_golden(render({false, false, false, true}), "scene_trees", kTolerance));
}
TEST_F(SceneGoldens, AllFourPasses) {
  EXPECT_TRUE(test::matches_golden(render({}), "scene_all", kTolerance));
}

// The sky is drawn last, only where the other passes left the depth empty: every pixel is the
// sky's where no geometry was drawn and the geometry's elsewhere, exactly as with the sky first.
TEST_F(SceneGoldens, SkyFillsExactlyThePixelsNoGeometryCovers) {
  const auto all = render({});
  const auto geometry = render({false, true, true, true});
  const auto sky = render({true, false, false, false});
  std::size_t sky_pixels = 0, mismatched = 0;
  for (std::size_t i = 0; i < std::size_t{kWidth} * kHeight; ++i) {
    const std::uint8_t* g = &geometry.pixels[i * 4];
    const bool empty = g[0] == 0 && g[1] == 0 && g[2] == 0;  // the clear colour
    const auto& want = empty ? sky : geometry;
    sky_pixels += empty ? 1 : 0;
    for (int c = 0; c < 4; ++c) mismatched += all.pixels[i * 4 + c] != want.pixels[i * 4 + c] ? 1 : 0;
  }
  EXPECT_GT(sky_pixels, std::size_t{kWidth} * kHeight / 20) << "the overview should show some sky";
  EXPECT_EQ(mismatched, 0u);
}

// Trees outside every view are not drawn, and culling changes no pixel: a planner's eye on the
// avenue has most of the campus's trees behind or beside it.
TEST_F(SceneGoldens, TreesOutsideTheViewAreCulledWithoutChangingAPixel) {
  const glm::vec3 eye(8, -200, 1.7f), ahead(-30, -87, 12);
  render::SceneStats culled{}, every{};
  const auto with_culling = render({false, false, false, true}, eye, ahead, true, &culled);
  const auto without = render({false, false, false, true}, eye, ahead, false, &every);
  EXPECT_EQ(every.tree_instances, scene_->trees.size());
  EXPECT_GT(culled.tree_instances, 0u);
  EXPECT_LT(culled.tree_instances, scene_->trees.size() / 2);
  EXPECT_EQ(with_culling.pixels, without.pixels);
  // Looking straight up from 100 m above the avenue no tree is in view.
  const glm::vec3 high(8, -200, 100);
  render::SceneStats up{};
  (void)render({false, false, false, true}, high, high + glm::vec3(0.01f, 0.0f, 100.0f), true, &up);
  EXPECT_EQ(up.tree_instances, 0u);
}
