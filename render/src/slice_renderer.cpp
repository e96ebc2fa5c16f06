// @brief SliceRenderer: one quad at the slice height, the field through the report's ramp.
#include "render/slice_renderer.hpp"

#include <glm/mat4x4.hpp>

#include "assets/analysis/rssi_scale.hpp"
#include "common/panic.hpp"
#include "frame_uniforms.hpp"
#include "render/descriptors.hpp"
#include "render/dynamic_rendering.hpp"
#include "render/pipeline_builder.hpp"
#include "slice_frag.spv.h"
#include "slice_vert.spv.h"

namespace wifixr::render {

namespace {

struct SliceUniforms {  // shaders/include/slice.glsl (std140)
  glm::mat4 view_proj[kMaxPassViews];
  glm::vec4 grid;
  glm::vec4 area;
  glm::vec4 scale;
  glm::ivec4 info;
};
static_assert(sizeof(SliceUniforms) == kMaxPassViews * 64 + 4 * 16);

}  // namespace

SliceRenderer::SliceRenderer(VulkanContext& ctx, VkFormat color_format, VkFormat depth_format)
    : ctx_(ctx), color_format_(color_format), depth_format_(depth_format) {
  const VkDevice dev = ctx.device();
  const std::vector<std::uint8_t> texels = assets::rssi_ramp_texels();
  const std::span<const std::uint8_t> layer(texels);
  ramp_ = make_texture_rgba8(ctx, assets::kRssiRampTexels, 1, std::span(&layer, 1), false, false);
  linear_ = make_clamped_sampler(dev, VK_FILTER_LINEAR);
  const VkShaderStageFlags both = VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT;
  const VkDescriptorSetLayoutBinding b[4] = {
      {0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER_DYNAMIC, 1, both, nullptr},
      {1, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER_DYNAMIC, 1, VK_SHADER_STAGE_FRAGMENT_BIT, nullptr},
      {2, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, VK_SHADER_STAGE_FRAGMENT_BIT, nullptr},
      {3, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, VK_SHADER_STAGE_FRAGMENT_BIT, nullptr}};
  set_layout_ = make_set_layout(dev, b);
  layout_ = make_pipeline_layout(dev, set_layout_.get());
}

SliceRenderer::~SliceRenderer() = default;

DeviceHandle<VkPipeline> SliceRenderer::build_pipeline(std::uint32_t view_mask) const {
  PipelineDesc pd;
  pd.vertex = WIFIXR_SHADER(spv_slice_vert);
  pd.fragment = WIFIXR_SHADER(spv_slice_frag);
  pd.layout = layout_.get();
  pd.color_format = color_format_;
  pd.depth_format = depth_format_;
  pd.cull = VK_CULL_MODE_NONE;  // seen from below too (a slice above the eye)
  pd.alpha_blend = true;
  pd.view_mask = view_mask;
  return build_graphics_pipeline(ctx_.device(), pd);
}

void SliceRenderer::record(FrameRing& frames, std::span<const View> views, const RenderTargetRef& target,
                           const VolumeRenderer& volume, const ptf::PtfParams& params,
                           const SliceSettings& settings) {
  WIFIXR_ASSERT(!views.empty() && views.size() <= 2 && views.size() == target.layers);
  if (!settings.on) return;
  const bool multiview = views.size() > 1;
  DeviceHandle<VkPipeline>& pipeline = multiview ? multiview_pipeline_ : pipeline_;
  if (!pipeline) pipeline = build_pipeline(multiview ? 0b11u : 0u);  // first use: nothing at start-up
  VkCommandBuffer cmd = frames.current().cmd;

  const ptf::WifiLayers& l = volume.layers();
  SliceUniforms u{};
  for (std::size_t i = 0; i < views.size(); ++i) u.view_proj[i] = views[i].proj * views[i].T_view_enu;
  const float z = params.ground_z_m + settings.height_m;
  u.grid = {l.origin_enu_m, l.cell_m, z};
  u.area = {l.max_enu_m(), settings.height_m, settings.opacity};
  u.scale = {float(assets::kRssiScaleLoDbm), float(assets::kRssiScaleHiDbm), settings.threshold_dbm, 0.0f};
  u.info = {int(l.nx), int(l.ny), int(volume.packed_layers()), settings.network};
  const std::uint32_t offsets[2] = {frames.push_uniforms(std::as_bytes(std::span(&u, 1))),
                                    frames.push_uniforms(std::as_bytes(std::span(&params, 1)))};
  VkDescriptorSet set = frames.allocate_descriptor_set(set_layout_.get());
  const VkBuffer uniforms = frames.uniform_buffer(frames.current().slot);
  const VkImageLayout read = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL;
  DescriptorWrites(set)
      .buffer(0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER_DYNAMIC, {uniforms, 0, sizeof(SliceUniforms)})
      .buffer(1, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER_DYNAMIC, {uniforms, 0, sizeof(ptf::PtfParams)})
      .image(2, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, {linear_.get(), volume.field_view(), read})
      .image(3, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, {linear_.get(), ramp_.view(), read})
      .update(ctx_.device());

  // The scene passes' colour and depth writes land before this pass tests, blends and writes.
  wait_for_earlier_passes(cmd, true, true);

  const auto color = loaded_attachment(target.color_view, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL);
  const auto depth = loaded_attachment(target.depth_view, VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL);
  begin_rendering(cmd, target.extent, color, &depth, multiview ? 0b11u : 0u);
  set_viewport_and_scissor(cmd, target.extent);
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline.get());
  vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout_.get(), 0, 1, &set, 2, offsets);
  vkCmdDraw(cmd, 6, 1, 0, 0);
  vkCmdEndRendering(cmd);
}

}  // namespace wifixr::render
