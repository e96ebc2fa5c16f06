// @brief ComfortRenderer on lavapipe (validation on): the vignette darkens the edges and leaves
// the view's centre exactly as it was, the fade blackens everything, a zero shade records
// nothing, and a multiview pass gives each eye's single-view pixels.
#include <gtest/gtest.h>

#include "render/comfort_renderer.hpp"
#include "render/dynamic_rendering.hpp"
#include "render/frame_ring.hpp"
#include "render/render_target.hpp"
#include "vulkan_fixture.hpp"

using namespace wifixr;

namespace {

constexpr std::uint32_t kSize = 64;

class ComfortGpu : public test::VulkanTest {};

// Colour COLOR_ATTACHMENT_OPTIMAL, cleared to a mid grey.
void clear_grey(VkCommandBuffer cmd, const render::RenderTargetRef& t) {
  render::transition_image(
      cmd, t.color, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
      VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, 0,
      VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, 1, t.layers);
  VkClearValue grey{};
  grey.color = {{0.5f, 0.5f, 0.5f, 1.0f}};
  const auto color = render::cleared_attachment(t.color_view, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, grey);
  render::begin_rendering(cmd, t.extent, color, nullptr, t.layers > 1 ? 0b11u : 0u);
  vkCmdEndRendering(cmd);
}

int red(const assets::Rgba8Image& img, std::uint32_t x, std::uint32_t y) {
  return img.pixels[(std::size_t(y) * img.width + x) * 4];
}

}  // namespace

TEST_F(ComfortGpu, VignetteFadeAndMultiview) {
  render::ComfortRenderer comfort(ctx(), VK_FORMAT_R8G8B8A8_SRGB);
  render::FrameRing frames(ctx(), 1);
  const render::View left =
      render::look_at_view({0, 0, 1.5f}, {0, 10, 1.5f}, render::symmetric_fov(90.0f, 1.0f));
  render::View right = left;
  right.proj[2][0] = -0.2f;  // an off-centre eye: its view centre is shifted right
  render::OffscreenTarget vignette(ctx(), {kSize, kSize}), faded(ctx(), {kSize, kSize}),
      none(ctx(), {kSize, kSize}), right_single(ctx(), {kSize, kSize}), stereo(ctx(), {kSize, kSize}, 2);
  const render::View eyes[2] = {left, right};
  frames.begin();
  VkCommandBuffer cmd = frames.current().cmd;
  for (auto* t : {&vignette, &faded, &none, &right_single, &stereo}) clear_grey(cmd, t->ref());
  comfort.record(frames, std::span(&left, 1), vignette.ref(), {0.8f, 0.0f});
  comfort.record(frames, std::span(&left, 1), faded.ref(), {0.0f, 1.0f});
  comfort.record(frames, std::span(&left, 1), none.ref(), {0.0f, 0.0f});
  comfort.record(frames, std::span(&right, 1), right_single.ref(), {0.8f, 0.0f});
  comfort.record(frames, eyes, stereo.ref(), {0.8f, 0.0f});
  frames.submit();
  frames.wait_all();
  const auto v = vignette.read_color(), f = faded.read_color(), n = none.read_color();
  const int grey = red(n, kSize / 2, kSize / 2);
  EXPECT_NEAR(grey, 188, 2) << "0.5 linear in sRGB";
  EXPECT_EQ(red(v, kSize / 2, kSize / 2), grey) << "the centre is untouched";
  EXPECT_LT(red(v, 0, 0), grey / 2) << "the corner is dark";
  EXPECT_LT(red(v, 0, kSize / 2), red(v, kSize / 4, kSize / 2)) << "darker towards the edge";
  EXPECT_EQ(red(f, kSize / 2, kSize / 2), 0) << "a full fade is black";
  EXPECT_EQ(red(f, 3, 60), 0);
  EXPECT_EQ(render::view_centre_ndc(left), glm::vec2(0.0f));
  EXPECT_GT(render::view_centre_ndc(right).x, 0.1f);
  const auto r = right_single.read_color();
  EXPECT_GT(red(r, kSize - 1, kSize / 2), red(r, 0, kSize / 2)) << "the ring follows the view's centre";
  EXPECT_EQ(stereo.read_color(0).pixels, v.pixels) << "multiview: left layer";
  EXPECT_EQ(stereo.read_color(1).pixels, r.pixels) << "multiview: right layer";
}
