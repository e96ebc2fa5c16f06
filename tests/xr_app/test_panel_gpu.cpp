// @brief The overlay on lavapipe: the real PanelUi rendered through ImGui's Vulkan backend into
// the atlas, then drawn in the world as depth-tested quads (panel, probe label, beam, marker).
#include <gtest/gtest.h>
#include <imgui.h>

#include <cstring>
#include <glm/geometric.hpp>

#include "golden_image.hpp"
#include "panel/panel_ui.hpp"
#include "panel/probe.hpp"
#include "ptf/analytic_layers.hpp"
#include "render/frame_ring.hpp"
#include "render/overlay_renderer.hpp"
#include "render/render_target.hpp"
#include "render/view.hpp"
#include "vulkan_fixture.hpp"

using namespace wifixr;

namespace {

constexpr std::uint32_t kSize = 256;

class PanelOverlay : public test::VulkanTest {};

// Clears colour to a grey-blue and depth to 0 (infinitely far), except the lower-left quarter
// where depth is 1 (the near plane): anything drawn there must be hidden. Every layer.
void clear_with_occluder(VkCommandBuffer cmd, const render::RenderTargetRef& t) {
  render::transition_image(
      cmd, t.color, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
      VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, 0,
      VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, 1, t.layers);
  render::transition_image(
      cmd, t.depth, VK_IMAGE_ASPECT_DEPTH_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
      VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL, VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT, 0,
      VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT,
      VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT, 1, t.layers);
  VkRenderingAttachmentInfo color{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
  color.imageView = t.color_view;
  color.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
  color.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
  color.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
  color.clearValue.color = {{0.2f, 0.3f, 0.45f, 1.0f}};
  VkRenderingAttachmentInfo depth{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
  depth.imageView = t.depth_view;
  depth.imageLayout = VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL;
  depth.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
  depth.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
  depth.clearValue.depthStencil = {0.0f, 0};
  VkRenderingInfo ri{VK_STRUCTURE_TYPE_RENDERING_INFO};
  ri.renderArea = {{0, 0}, t.extent};
  ri.layerCount = t.layers;
  ri.colorAttachmentCount = 1;
  ri.pColorAttachments = &color;
  ri.pDepthAttachment = &depth;
  vkCmdBeginRendering(cmd, &ri);
  VkClearAttachment near{VK_IMAGE_ASPECT_DEPTH_BIT, 0, {}};
  near.clearValue.depthStencil = {1.0f, 0};
  const VkClearRect rect{{{0, std::int32_t(kSize / 2)}, {kSize / 2, kSize / 2}}, 0, t.layers};
  vkCmdClearAttachments(cmd, 1, &near, 1, &rect);
  vkCmdEndRendering(cmd);
}

}  // namespace

TEST_F(PanelOverlay, DrawsThePanelAndProbeLabelInTheWorldBehindNearerDepth) {
  auto layers = ptf::default_campus_networks();
  auto params = ptf::default_params(layers);
  app::PanelUi ui;
  const assets::EnuFrame frame(assets::GeoPoint{52.0, 13.0, 40.0});
  const app::ProbeReading probe = app::probe_at({10.0f, 20.0f, 0.0f}, layers, params, frame);
  ImDrawData* draw = nullptr;
  for (int i = 0; i < 2; ++i) draw = ui.frame(1.0f / 90.0f, {}, true, params, layers, &probe);
  ASSERT_NE(draw, nullptr);
  ASSERT_GE(draw->CmdListsCount, 2) << "panel and label windows";

  render::OverlayRenderer overlay(ctx(), ui.context(),
                                  {std::uint32_t(app::kAtlasPx.x), std::uint32_t(app::kAtlasPx.y)},
                                  VK_FORMAT_R8G8B8A8_SRGB, VK_FORMAT_D32_SFLOAT, 2);
  render::OffscreenTarget target(ctx(), {kSize, kSize});
  render::FrameRing frames(ctx());
  // Eye 1.5 m up looking north; the panel 1 m ahead on the left, the label on the right.
  const render::View view = render::look_at_view({0.0f, 0.0f, 1.5f}, {0.0f, 10.0f, 1.5f},
                                                 render::symmetric_fov(60.0f, 1.0f), 0.05f);
  const float panel_v = float(app::kPanelPx.y) / float(app::kAtlasPx.y);
  render::OverlayQuad quads[4];
  quads[0].corner_enu_m = {-0.55f, 1.0f, 1.8f};
  quads[0].right_enu_m = {0.6f, 0.0f, 0.0f};
  quads[0].down_enu_m = {0.0f, 0.0f, -0.6f};
  quads[0].textured = true;
  quads[0].uv = {0.0f, 0.0f, 1.0f, panel_v};
  quads[1].corner_enu_m = {0.1f, 1.0f, 1.9f};
  quads[1].right_enu_m = {0.45f, 0.0f, 0.0f};
  quads[1].down_enu_m = {0.0f, 0.0f, -0.45f * float(app::kLabelPx.y) / float(app::kLabelPx.x)};
  quads[1].textured = true;
  quads[1].uv = {0.0f, panel_v, 1.0f, 1.0f};
  quads[2] = render::facing_ribbon({0.35f, 0.6f, 1.1f}, {0.3f, 1.0f, 1.55f}, 0.01f, {0.0f, 0.0f, 1.5f},
                                   {1.0f, 0.25f, 0.1f});
  quads[3] = render::facing_square({0.3f, 1.0f, 1.55f}, 0.03f, {0.0f, 0.0f, 1.5f}, {1.0f, 0.95f, 0.2f});

  for (int f = 0; f < 2; ++f) {  // twice: the second frame reuses the atlas and the backend's buffers
    frames.begin();
    clear_with_occluder(frames.current().cmd, target.ref());
    overlay.record_atlas(frames, draw);
    overlay.record(frames, view, target.ref(), quads);
    frames.submit();
  }
  frames.wait_all();
  const auto image = target.read_color();

  // The occluded quarter keeps the clear colour; the panel's visible part differs from it.
  const auto px = [&](std::uint32_t x, std::uint32_t y) {
    return &image.pixels[(std::size_t(y) * kSize + x) * 4];
  };
  const std::uint8_t* clear = px(2, kSize - 2);
  std::size_t occluded_changed = 0, panel_changed = 0;
  for (std::uint32_t y = kSize / 2; y < kSize; ++y)
    for (std::uint32_t x = 0; x < kSize / 2; ++x)
      if (std::memcmp(px(x, y), clear, 3) != 0) ++occluded_changed;
  for (std::uint32_t y = 60; y < kSize / 2; ++y)
    for (std::uint32_t x = 40; x < kSize / 2; ++x)
      if (std::memcmp(px(x, y), clear, 3) != 0) ++panel_changed;
  EXPECT_EQ(occluded_changed, 0u) << "the overlay must be hidden behind nearer depth";
  EXPECT_GT(panel_changed, 4000u) << "the panel shows above the occluder";
  EXPECT_TRUE(test::matches_golden(image, "panel_overlay", {3, 0.002}));

  // Multiview: both eyes in one pass into a 2-layer target give each eye's single-view pixels.
  // Only quads inside both frusta: lavapipe mis-renders primitives clipped in multiview passes
  // (render::multiview_reliable), which is why the walkthrough uses per-view there.
  const render::View right_eye = render::look_at_view({0.06f, 0.0f, 1.5f}, {0.06f, 10.0f, 1.5f},
                                                      render::symmetric_fov(60.0f, 1.0f), 0.05f);
  const render::OverlayQuad inside[3] = {quads[0], quads[1], quads[3]};
  render::OffscreenTarget left_target(ctx(), {kSize, kSize}), right_target(ctx(), {kSize, kSize});
  render::OffscreenTarget stereo(ctx(), {kSize, kSize}, 2);
  const render::View eyes[2] = {view, right_eye};
  frames.begin();
  clear_with_occluder(frames.current().cmd, left_target.ref());
  clear_with_occluder(frames.current().cmd, right_target.ref());
  clear_with_occluder(frames.current().cmd, stereo.ref());
  overlay.record_atlas(frames, draw);
  overlay.record(frames, view, left_target.ref(), inside);
  overlay.record(frames, right_eye, right_target.ref(), inside);
  overlay.record(frames, eyes, stereo.ref(), inside);
  frames.submit();
  frames.wait_all();
  const auto left = left_target.read_color(), right = right_target.read_color();
  EXPECT_EQ(stereo.read_color(0).pixels, left.pixels) << "left layer";
  EXPECT_EQ(stereo.read_color(1).pixels, right.pixels) << "right layer";
  EXPECT_NE(right.pixels, left.pixels) << "the eyes see the quads from different places";
}
