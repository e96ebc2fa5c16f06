/// @brief Vulkan 1.3 dynamic rendering in a few calls: an attachment that is loaded or cleared, a
/// pass over a render area, and the viewport + scissor that cover it.
///
/// Every pass of the renderers draws into the rectangle [0, extent) of its images (see
/// RenderTargetRef): these helpers take that extent and nothing else of the target.
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>

namespace wifixr::render {

/// An attachment of `view` (in `layout` during the pass) whose contents are kept from before
/// the pass, then stored (or discarded with VK_ATTACHMENT_STORE_OP_DONT_CARE).
VkRenderingAttachmentInfo loaded_attachment(VkImageView view, VkImageLayout layout,
                                            VkAttachmentStoreOp store = VK_ATTACHMENT_STORE_OP_STORE);

/// An attachment of `view` (in `layout` during the pass) cleared to `clear` at the start of the
/// pass and stored.
VkRenderingAttachmentInfo cleared_attachment(VkImageView view, VkImageLayout layout, VkClearValue clear);

/// vkCmdBeginRendering over [0, extent) with one colour attachment and, when `depth` is not
/// null, a depth attachment (the caller keeps both alive for the call). `view_mask` is 0 for one
/// view, or the multiview mask (bit i: layer i); the layer count is then 1, as Vulkan requires.
void begin_rendering(VkCommandBuffer cmd, VkExtent2D extent, const VkRenderingAttachmentInfo& color,
                     const VkRenderingAttachmentInfo* depth, std::uint32_t view_mask = 0);
/// A pass of `extent` with no attachments at all (its fragments only store to images or buffers).
void begin_rendering_without_attachments(VkCommandBuffer cmd, VkExtent2D extent);

/// The barrier before a pass that draws over earlier passes into the same target: their colour
/// writes land before this pass blends and writes colour; with `depth`, their depth writes land
/// before its depth tests (and its own depth writes, with `depth_writes`).
void wait_for_earlier_passes(VkCommandBuffer cmd, bool depth, bool depth_writes = false);

/// Dynamic viewport (depth range 0..1) and scissor, both exactly [0, extent).
void set_viewport_and_scissor(VkCommandBuffer cmd, VkExtent2D extent);

}  // namespace wifixr::render
