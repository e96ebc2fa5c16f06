// @brief ComfortRenderer: a full-target black quad with a radial alpha, last in each eye.
#include "render/comfort_renderer.hpp"

#include <algorithm>

#include "comfort_frag.spv.h"
#include "comfort_vert.spv.h"
#include "common/panic.hpp"
#include "render/descriptors.hpp"
#include "render/dynamic_rendering.hpp"
#include "render/pipeline_builder.hpp"

namespace wifixr::render {

namespace {
struct ComfortPush {
  glm::vec4 centres;  ///< view 0's centre (xy), view 1's (zw), NDC
  glm::vec4 shade;    ///< vignette, fade, aspect (width / height), 0
};
}  // namespace

glm::vec2 view_centre_ndc(const View& view) {
  const glm::vec4 c = view.proj * glm::vec4(0.0f, 0.0f, -1.0f, 1.0f);
  if (c.w <= 0.0f) return glm::vec2(0.0f);
  return glm::vec2(c) / c.w;
}

ComfortRenderer::ComfortRenderer(VulkanContext& ctx, VkFormat color_format)
    : ctx_(ctx), color_format_(color_format) {
  set_layout_ = make_set_layout(ctx.device(), {});
  const VkPushConstantRange push{VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof(ComfortPush)};
  layout_ = make_pipeline_layout(ctx.device(), set_layout_.get(), std::span(&push, 1));
  pipeline_ = build_pipeline(0);
}

DeviceHandle<VkPipeline> ComfortRenderer::build_pipeline(std::uint32_t view_mask) const {
  PipelineDesc pd;
  pd.vertex = WIFIXR_SHADER(spv_comfort_vert);
  pd.fragment = WIFIXR_SHADER(spv_comfort_frag);
  pd.layout = layout_.get();
  pd.color_format = color_format_;
  pd.depth_format = VK_FORMAT_UNDEFINED;
  pd.depth_test = false;
  pd.depth_write = false;
  pd.cull = VK_CULL_MODE_NONE;
  pd.alpha_blend = true;
  pd.view_mask = view_mask;
  return build_graphics_pipeline(ctx_.device(), pd);
}

void ComfortRenderer::record(FrameRing& frames, std::span<const View> views, const RenderTargetRef& target,
                             ComfortShade shade) {
  WIFIXR_ASSERT(!views.empty() && views.size() <= 2 && views.size() == target.layers);
  if (!shade.visible()) return;
  const bool multiview = views.size() > 1;
  if (multiview && !multiview_pipeline_) multiview_pipeline_ = build_pipeline(0b11u);
  VkCommandBuffer cmd = frames.current().cmd;

  // The earlier passes' colour writes land before we blend over them.
  wait_for_earlier_passes(cmd, false);

  const glm::vec2 c0 = view_centre_ndc(views[0]), c1 = view_centre_ndc(views[views.size() - 1]);
  const ComfortPush p{glm::vec4(c0, c1),
                      glm::vec4(std::clamp(shade.vignette, 0.0f, 1.0f), std::clamp(shade.fade, 0.0f, 1.0f),
                                float(target.extent.width) / float(target.extent.height), 0.0f)};
  const auto color = loaded_attachment(target.color_view, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL);
  begin_rendering(cmd, target.extent, color, nullptr, multiview ? 0b11u : 0u);
  set_viewport_and_scissor(cmd, target.extent);
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS,
                    multiview ? multiview_pipeline_.get() : pipeline_.get());
  vkCmdPushConstants(cmd, layout_.get(), VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof p, &p);
  vkCmdDraw(cmd, 6, 1, 0, 0);
  vkCmdEndRendering(cmd);
}

}  // namespace wifixr::render
