// @brief Multiview single-pass stereo gives the same pixels as one pass per eye (scene + volume).
#include <gtest/gtest.h>

#include <array>
#include <filesystem>
#include <span>

#include "assets/scene/map_image.hpp"
#include "ptf/analytic_layers.hpp"
#include "render/scene_renderer.hpp"
#include "render/volume_renderer.hpp"
#include "test_scenes.hpp"
#include "vulkan_fixture.hpp"

using namespace wifixr;

namespace {

constexpr VkExtent2D kEye{160, 128};

ptf::WifiLayers two_domes() {
  std::vector<ptf::AnalyticNetwork> nets = {{"west", 1, {0.9f, 0.4f, 0.1f}, {{{-15.0f, 0.0f}, -25.0f, 2.5f}}},
                                            {"east", 1, {0.1f, 0.5f, 0.9f}, {{{15.0f, 5.0f}, -27.0f, 2.5f}}}};
  return ptf::make_analytic_layers(nets, {-50.0f, -50.0f}, {50.0f, 50.0f}, 2.0f);
}

// Two eyes 64 mm apart with the asymmetric (outward-wider) FOVs a headset reports, high above
// the test campus so that all of it lies inside both views: lavapipe mis-renders clipped
// primitives under multiview (render::multiview_reliable), and this test checks our code.
std::array<render::View, 2> eye_views() {
  const glm::vec3 centre(0.0f, -150.0f, 150.0f);
  const auto look = render::look_at_view(centre, {0.0f, 0.0f, 0.0f}, render::symmetric_fov(60.0f, 1.25f));
  const glm::mat3 R_view_enu(look.T_view_enu);
  const glm::vec3 right = glm::transpose(R_view_enu) * glm::vec3(1, 0, 0);
  const glm::quat q = glm::quat_cast(glm::transpose(R_view_enu));
  const render::Fov left{-0.70f, 0.60f, 0.55f, -0.60f}, right_fov{-0.60f, 0.70f, 0.55f, -0.60f};
  return {render::make_view(centre - 0.032f * right, q, left),
          render::make_view(centre + 0.032f * right, q, right_fov)};
}

struct Difference {
  int worst = 0;
  std::size_t differing = 0;
};

Difference compare(const assets::Rgba8Image& a, const assets::Rgba8Image& b) {
  Difference d;
  for (std::size_t i = 0; i < a.pixels.size(); ++i) {
    const int x = std::abs(int(a.pixels[i]) - int(b.pixels[i]));
    d.worst = std::max(d.worst, x);
    d.differing += x != 0;
  }
  return d;
}

void write_on_failure(const assets::Rgba8Image& img, const std::string& name) {
  (void)assets::write_png(std::filesystem::path(WIFIXR_TEST_OUTPUT_DIR) / (name + ".png"), img);
}

// The variant of the volume pass: "fragment", "compute" or "half" (fragment, half resolution).
class Multiview : public test::VulkanTest, public ::testing::WithParamInterface<const char*> {};

}  // namespace

// Each variant of the volume pass (fragment, compute, fragment at half resolution) under
// multiview and per view.
TEST_P(Multiview, SamePixelsAsOnePassPerEye) {
  const std::string variant = GetParam();
  assets::Mesh buildings;
  test::append_box(buildings, {-8.0f, -30.0f, 0.0f}, {8.0f, -22.0f, 14.0f}, {0.8f, 0.7f, 0.6f});
  test::append_box(buildings, {20.0f, 10.0f, 0.0f}, {35.0f, 30.0f, 25.0f}, {0.7f, 0.3f, 0.3f});
  render::SceneRenderer scene(ctx(), test::make_test_scene(buildings, 60.0f));
  const auto layers = two_domes();
  render::VolumeOptions vo;
  vo.compute = variant == "compute";
  const render::MarchMode mode =
      variant == "half" ? render::MarchMode::kShellsHalf : render::MarchMode::kShells;
  auto volume = render::VolumeRenderer::create(ctx(), layers, vo);
  ASSERT_TRUE(volume.ok()) << volume.error().message();
  ptf::PtfParams params = ptf::default_params(layers);
  params.iso_dbm = -60.0f;
  params.iso_width_db = 2.0f;
  params.box_top_m = 40.0f;
  ptf::apply_mix(params, ptf::PtfMix::kAll);  // silhouette + specular: view-dependent terms per eye
  const auto views = eye_views();
  render::FrameRing frames(ctx());

  std::array<assets::Rgba8Image, 2> per_view;
  for (int eye = 0; eye < 2; ++eye) {
    render::OffscreenTarget target(ctx(), kEye);
    frames.begin();
    scene.record(frames, views[eye], target.ref());
    (*volume)->record(frames, views[eye], target.ref(), params, mode);
    frames.submit();
    frames.wait_all();
    per_view[eye] = target.read_color();
  }

  render::OffscreenTarget stereo(ctx(), kEye, 2);
  frames.begin();
  scene.record(frames, std::span<const render::View>(views), stereo.ref());
  (*volume)->record(frames, std::span<const render::View>(views), stereo.ref(), params, mode);
  frames.submit();
  frames.wait_all();

  for (std::uint32_t eye = 0; eye < 2; ++eye) {
    const auto multi = stereo.read_color(eye);
    const auto d = compare(multi, per_view[eye]);
    if (d.differing) {
      write_on_failure(multi, "multiview_" + variant + "_eye" + std::to_string(eye) + "_actual");
      write_on_failure(per_view[eye], "multiview_" + variant + "_eye" + std::to_string(eye) + "_per_view");
    }
    // Same shaders, same inputs: bit-identical.
    EXPECT_EQ(d.differing, 0u) << variant << " eye " << eye << ": worst channel difference " << d.worst;
  }
  // The eyes must differ (parallax and per-eye PTF terms), or the comparison proves nothing.
  EXPECT_GT(compare(per_view[0], per_view[1]).differing, kEye.width * kEye.height / 20);
}

INSTANTIATE_TEST_SUITE_P(VolumeVariants, Multiview, ::testing::Values("fragment", "compute", "half"),
                         [](const auto& p) { return std::string(p.param); });
