// @brief The scene depth buffer the volume pass relies on: building pixels hold their distance.
#include <gtest/gtest.h>

#include <array>

#include "render/frame_ring.hpp"
#include "render/render_target.hpp"
#include "render/scene_renderer.hpp"
#include "render/view.hpp"
#include "test_scenes.hpp"
#include "vulkan_fixture.hpp"

using namespace wifixr;
using wifixr::test::VulkanTest;

namespace {
constexpr std::uint32_t kSize = 64;

// A camera 5 m above the ground at the origin looking north at a 20 m tall box whose south wall
// stands 45 m away.
struct WallScene {
  assets::Scene scene;
  render::View view;
  WallScene() {
    assets::Mesh mesh;
    test::append_box(mesh, {-10, 45, 0}, {10, 55, 20}, {0.9f, 0.2f, 0.2f});
    scene = test::make_test_scene(std::move(mesh));
    view = render::look_at_view({0, 0, 5}, {0, 100, 5}, render::symmetric_fov(60, 1.0f), 0.1f);
  }
};
}  // namespace

TEST_F(VulkanTest, DepthAtBuildingPixelIsTheBuildingsDistance) {
  WallScene w;
  render::SceneRenderer renderer(ctx(), w.scene);
  render::OffscreenTarget target(ctx(), {kSize, kSize});
  render::FrameRing frames(ctx());
  render::render_once(frames, renderer, w.view, target.ref());
  const auto depth = target.read_depth();
  const auto color = target.read_color();

  // Centre pixel: on the wall, 45 m along the forward axis.
  const std::size_t centre = (kSize / 2) * kSize + kSize / 2;
  EXPECT_NEAR(render::linear_depth_m(depth[centre], w.view.near_m), 45.0f, 0.01f);
  // The wall is lit red, not sky blue.
  EXPECT_GT(color.pixels[centre * 4 + 0], color.pixels[centre * 4 + 2] + 60);
  // Top-left pixel looks above the 20 m wall (its ray climbs ~26 m at 45 m): sky, depth 0.
  EXPECT_EQ(depth[0], 0.0f);
  // Bottom-centre pixel sees the ground (map) in front of the wall: nearer than 45 m.
  const std::size_t bottom = (kSize - 1) * kSize + kSize / 2;
  const float ground_m = render::linear_depth_m(depth[bottom], w.view.near_m);
  EXPECT_GT(ground_m, 5.0f);
  EXPECT_LT(ground_m, 45.0f);
}

TEST_F(VulkanTest, BuildingsOccludeTheMapAndBackFacesAreCulled) {
  WallScene w;
  render::SceneRenderer renderer(ctx(), w.scene);
  render::OffscreenTarget target(ctx(), {kSize, kSize});
  render::FrameRing frames(ctx());
  render::ScenePasses only_buildings{false, true, false, false};
  render::render_once(frames, renderer, w.view, target.ref(), only_buildings);
  const auto depth = target.read_depth();
  const std::size_t centre = (kSize / 2) * kSize + kSize / 2;
  // With culling correct, the nearest (south) face is what we see, not the far north face at 55 m.
  EXPECT_NEAR(render::linear_depth_m(depth[centre], w.view.near_m), 45.0f, 0.01f);
  EXPECT_EQ(renderer.last_stats().draws, 1u);
  EXPECT_EQ(renderer.last_stats().triangles, 12u);
}

// A scene that names a cubemap shows it as the sky: faces in Vulkan order (+x, −x, +y, −y, +z,
// −z) of the ENU frame, so looking east shows face 0, north face 2, straight up face 4.
TEST_F(VulkanTest, SkyCubemapFacesFollowTheEnuAxes) {
  assets::Scene scene = test::make_test_scene({});
  std::array<assets::Rgba8Image, 6> faces;
  const std::uint8_t colours[6][3] = {{255, 0, 0},   {0, 255, 0},   {0, 0, 255},
                                      {255, 255, 0}, {255, 0, 255}, {0, 255, 255}};
  for (int f = 0; f < 6; ++f) {
    faces[f].width = faces[f].height = 4;
    for (int p = 0; p < 16; ++p)
      faces[f].pixels.insert(faces[f].pixels.end(), {colours[f][0], colours[f][1], colours[f][2], 255});
  }
  scene.sky_cubemap = faces;
  render::SceneRenderer renderer(ctx(), scene);
  render::OffscreenTarget target(ctx(), {16, 16});
  render::FrameRing frames(ctx());
  const render::ScenePasses sky_only{true, false, false, false};
  auto centre_colour = [&](glm::vec3 look) {
    render::render_once(
        frames, renderer,
        render::look_at_view({0, 0, 10}, glm::vec3(0, 0, 10) + look, render::symmetric_fov(30, 1.0f)),
        target.ref(), sky_only);
    const auto img = target.read_color();
    const std::size_t c = (8 * 16 + 8) * 4;
    return std::array<int, 3>{img.pixels[c], img.pixels[c + 1], img.pixels[c + 2]};
  };
  EXPECT_EQ(centre_colour({1, 0, 0}), (std::array<int, 3>{255, 0, 0}));    // east: +x
  EXPECT_EQ(centre_colour({0, 1, 0}), (std::array<int, 3>{0, 0, 255}));    // north: +y
  EXPECT_EQ(centre_colour({0, 0, 1}), (std::array<int, 3>{255, 0, 255}));  // up: +z
  EXPECT_EQ(centre_colour({-1, 0, 0}), (std::array<int, 3>{0, 255, 0}));   // west: −x
}
