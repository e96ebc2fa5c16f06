// @brief Golden images of the scene passes (paper Fig. 1 a–d) on the generated default campus.
#include <cmath>
#include <filesystem>

#include <unistd.h>

#include <gtest/gtest.h>

#include "assets/scene/scene.hpp"
#include "golden_image.hpp"
#include "render/frame_ring.hpp"
#include "render/render_target.hpp"
#include "render/scene_renderer.hpp"
#include "generated_campus.hpp"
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
                            glm::vec3 target_enu = {0, 0, 0}) {
    render::SceneRenderer renderer(ctx(), *scene_);
    render::OffscreenTarget target(ctx(), {kWidth, kHeight});
    render::FrameRing frames(ctx());
    const auto view =
        render::look_at_view(eye, target_enu, render::symmetric_fov(55.0f, float(kWidth) / float(kHeight)));
    render::render_once(frames, renderer, view, target.ref(), passes);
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
  const glm::vec3 ahead = eye + 100.0f * glm::vec3(std::sin(az) * std::cos(el), std::cos(az) * std::cos(el), std::sin(el));
  EXPECT_TRUE(test::matches_golden(render({true, false, false, false}, eye, ahead), "scene_sky", kTolerance));
}
TEST_F(SceneGoldens, BuildingsOnly) {
  EXPECT_TRUE(test::matches_golden(render({false, true, false, false}), "scene_buildings", kTolerance));
}
TEST_F(SceneGoldens, MapOnly) { EXPECT_TRUE(test::matches_golden(render({false, false, true, false}), "scene_map", kTolerance)); }
TEST_F(SceneGoldens, TreesOnly) {
  EXPECT_TRUE(test::matches_golden(render({false, false, false, true}), "scene_trees", kTolerance));
}
TEST_F(SceneGoldens, AllFourPasses) { EXPECT_TRUE(test::matches_golden(render({}), "scene_all", kTolerance)); }
