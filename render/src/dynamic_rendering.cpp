#include "render/dynamic_rendering.hpp"

#include "render/gpu_resources.hpp"

namespace wifixr::render {

VkRenderingAttachmentInfo loaded_attachment(VkImageView view, VkImageLayout layout,
                                            VkAttachmentStoreOp store) {
  VkRenderingAttachmentInfo a{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
  a.imageView = view;
  a.imageLayout = layout;
  a.loadOp = VK_ATTACHMENT_LOAD_OP_LOAD;
  a.storeOp = store;
  return a;
}

VkRenderingAttachmentInfo cleared_attachment(VkImageView view, VkImageLayout layout, VkClearValue clear) {
  VkRenderingAttachmentInfo a = loaded_attachment(view, layout);
  a.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
  a.clearValue = clear;
  return a;
}

void begin_rendering(VkCommandBuffer cmd, VkExtent2D extent, const VkRenderingAttachmentInfo& color,
                     const VkRenderingAttachmentInfo* depth, std::uint32_t view_mask) {
  VkRenderingInfo ri{VK_STRUCTURE_TYPE_RENDERING_INFO};
  ri.renderArea = {{0, 0}, extent};
  ri.layerCount = 1;
  ri.viewMask = view_mask;
  ri.colorAttachmentCount = 1;
  ri.pColorAttachments = &color;
  ri.pDepthAttachment = depth;
  vkCmdBeginRendering(cmd, &ri);
}

void begin_rendering_without_attachments(VkCommandBuffer cmd, VkExtent2D extent) {
  VkRenderingInfo ri{VK_STRUCTURE_TYPE_RENDERING_INFO};
  ri.renderArea = {{0, 0}, extent};
  ri.layerCount = 1;
  vkCmdBeginRendering(cmd, &ri);
}

void set_viewport_and_scissor(VkCommandBuffer cmd, VkExtent2D extent) {
  const VkViewport viewport{0.0f, 0.0f, float(extent.width), float(extent.height), 0.0f, 1.0f};
  const VkRect2D scissor{{0, 0}, extent};
  vkCmdSetViewport(cmd, 0, 1, &viewport);
  vkCmdSetScissor(cmd, 0, 1, &scissor);
}

void wait_for_earlier_passes(VkCommandBuffer cmd, bool depth, bool depth_writes) {
  VkPipelineStageFlags2 src = VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                        dst = VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT;
  VkAccessFlags2 written = VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT,
                 used = VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT;
  if (depth) {
    src |= VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT;
    written |= VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT;
    dst |= VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT;
    used |= VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT;
    if (depth_writes) used |= VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT;
  }
  memory_barrier(cmd, src, written, dst, used);
}

}  // namespace wifixr::render
