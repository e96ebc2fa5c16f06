// @brief The volume at half resolution (MarchMode::kShellsHalf) against one ray per pixel:
// pixel (2i, 2j) is its own ray, edges are marched at full resolution, the rest interpolated; and
// a render area smaller than the images (the frame budget's) gives the same pixels.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "assets/scene/map_image.hpp"
#include "image_metrics.hpp"
#include "ptf/analytic_layers.hpp"
#include "render/scene_renderer.hpp"
#include "render/volume_renderer.hpp"
#include "test_scenes.hpp"
#include "vulkan_fixture.hpp"

using namespace wifixr;

namespace {

class HalfResolution : public test::VulkanTest {
 protected:
  void SetUp() override {
    test::VulkanTest::SetUp();
    assets::Mesh buildings;  // in front of the domes: depth edges across them
    test::append_box(buildings, {-8.0f, -30.0f, 0.0f}, {8.0f, -22.0f, 14.0f}, {0.8f, 0.7f, 0.6f});
    test::append_box(buildings, {20.0f, 10.0f, 0.0f}, {35.0f, 30.0f, 25.0f}, {0.7f, 0.3f, 0.3f});
    scene_ = std::make_unique<render::SceneRenderer>(ctx(), test::make_test_scene(buildings, 60.0f));
    std::vector<ptf::AnalyticNetwork> nets = {
        {"west", 1, {0.9f, 0.4f, 0.1f}, {{{-15.0f, 0.0f}, -25.0f, 2.5f}}},
        {"east", 6, {0.1f, 0.5f, 0.9f}, {{{15.0f, 5.0f}, -27.0f, 2.5f}}}};
    layers_ = ptf::make_analytic_layers(nets, {-50.0f, -50.0f}, {50.0f, 50.0f}, 2.0f);
    params_ = ptf::default_params(layers_);
    params_.iso_dbm = -60.0f;
    params_.iso_width_db = 2.0f;
    params_.box_top_m = 40.0f;
    ptf::apply_mix(params_, ptf::PtfMix::kAll);
    auto v = render::VolumeRenderer::create(ctx(), layers_);
    ASSERT_TRUE(v.ok()) << v.error().message();
    volume_ = std::move(v).value();
    frames_ = std::make_unique<render::FrameRing>(ctx());
  }
  void TearDown() override {
    frames_.reset();
    volume_.reset();
    scene_.reset();
    test::VulkanTest::TearDown();
  }
  // A low oblique view across both domes, the buildings in front of them.
  render::View view(VkExtent2D size) const {
    return render::look_at_view({-5.0f, -52.0f, 14.0f}, {3.0f, 3.0f, 9.0f},
                                render::symmetric_fov(60.0f, float(size.width) / float(size.height)));
  }
  // Scene + volume into `ref` (its render area may be smaller than its images).
  void draw(render::MarchMode mode, const render::RenderTargetRef& ref) {
    frames_->begin();
    scene_->record(*frames_, view(ref.extent), ref);
    volume_->record(*frames_, view(ref.extent), ref, params_, mode);
    frames_->submit();
    frames_->wait_all();
  }
  assets::Rgba8Image render(render::MarchMode mode, VkExtent2D size) {
    render::OffscreenTarget target(ctx(), size);
    draw(mode, target.ref());
    return target.read_color();
  }

  std::unique_ptr<render::SceneRenderer> scene_;
  ptf::WifiLayers layers_;
  ptf::PtfParams params_;
  std::unique_ptr<render::VolumeRenderer> volume_;
  std::unique_ptr<render::FrameRing> frames_;
};

int channel_difference(const assets::Rgba8Image& a, const assets::Rgba8Image& b, std::size_t pixel) {
  int worst = 0;
  for (std::size_t c = 0; c < 3; ++c)
    worst = std::max(worst, std::abs(int(a.pixels[4 * pixel + c]) - int(b.pixels[4 * pixel + c])));
  return worst;
}

void write_pair(const assets::Rgba8Image& actual, const assets::Rgba8Image& expected,
                const std::string& stem) {
  const auto dir = std::filesystem::path(WIFIXR_TEST_OUTPUT_DIR) / "images";
  std::filesystem::create_directories(dir);
  (void)assets::write_png(dir / (stem + ".actual.png"), actual);
  (void)assets::write_png(dir / (stem + ".expected.png"), expected);
}

}  // namespace

// Odd sizes: the last column and row have no texel beyond them and are marched themselves.
TEST_F(HalfResolution, EvenPixelsAreTheirOwnRaysAndTheImageStaysWithin40dB) {
  const VkExtent2D size{181, 135};
  const auto full = render(render::MarchMode::kShells, size);
  const auto half = render(render::MarchMode::kShellsHalf, size);
  int worst_even = 0;
  std::size_t volume_pixels = 0;
  const auto scene_only = [&] {
    render::OffscreenTarget target(ctx(), size);
    frames_->begin();
    scene_->record(*frames_, view(size), target.ref());
    frames_->submit();
    frames_->wait_all();
    return target.read_color();
  }();
  for (std::uint32_t y = 0; y < size.height; y += 2)
    for (std::uint32_t x = 0; x < size.width; x += 2)
      worst_even = std::max(worst_even, channel_difference(full, half, std::size_t(y) * size.width + x));
  for (std::size_t i = 0; i < std::size_t(size.width) * size.height; ++i)
    volume_pixels += channel_difference(full, scene_only, i) > 8;
  const double db = test::psnr_rgb(half.pixels, full.pixels);
  std::printf(
      "half resolution vs one ray per pixel: %.1f dB, even pixels within %d levels, %zu volume pixels\n", db,
      worst_even, volume_pixels);
  const bool enough_volume = volume_pixels > std::size_t(size.width) * size.height / 5;
  if (worst_even > 1 || db < 40.0 || !enough_volume) write_pair(half, full, "half_resolution");
  // The view must show a good deal of volume, or the comparison proves little.
  EXPECT_TRUE(enough_volume) << volume_pixels << " pixels show the volume";
  // The same ray and code; only the RGBA16F image between march and blend rounds differently.
  EXPECT_LE(worst_even, 1);
  EXPECT_GE(db, 40.0);
}

// The frame budget draws into part of the swapchain images (RenderTargetRef::extent <
// image_extent): the half-resolution images are allocated for the whole, addressed by the area.
TEST_F(HalfResolution, ARenderAreaInsideLargerImagesGivesTheAreasPixels) {
  const VkExtent2D area{121, 95}, images{200, 160};
  const auto exact = render(render::MarchMode::kShellsHalf, area);
  render::OffscreenTarget big(ctx(), images);
  auto ref = big.ref();
  ref.extent = area;
  ref.image_extent = images;
  draw(render::MarchMode::kShellsHalf, ref);
  const auto drawn = big.read_color();
  int worst = 0;
  assets::Rgba8Image crop{area.width, area.height, {}};
  for (std::uint32_t y = 0; y < area.height; ++y)
    for (std::uint32_t x = 0; x < area.width; ++x)
      for (std::uint32_t c = 0; c < 4; ++c) {
        const auto v = drawn.pixels[4 * (std::size_t(y) * images.width + x) + c];
        crop.pixels.push_back(v);
        worst =
            std::max(worst, std::abs(int(v) - int(exact.pixels[4 * (std::size_t(y) * area.width + x) + c])));
      }
  if (worst > 0) write_pair(crop, exact, "half_resolution_area");
  EXPECT_EQ(worst, 0);
}
