/// @brief Where a view is drawn: colour + depth images (non-owning refs) and an owning offscreen target.
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>
#include <vector>

#include "assets/scene/map_image.hpp"
#include "render/gpu_resources.hpp"
#include "render/vk_context.hpp"

namespace wifixr::render {

/// Observing references to the images a pass renders into (an offscreen target's, or a
/// swapchain's). Layouts on entry are UNDEFINED (contents are cleared); on exit colour is
/// COLOR_ATTACHMENT_OPTIMAL and depth DEPTH_ATTACHMENT_OPTIMAL.
///
/// Both views are VK_IMAGE_VIEW_TYPE_2D_ARRAY views of all `layers` layers of their images: one
/// layer for one view, two for both eyes drawn at once with multiview (layer i is view i). The volume pass
/// samples the depth view as a sampler2DArray.
///
/// The render area: every pass draws the views' full field of view into the rectangle
/// [0, extent.width) × [0, extent.height) pixels of each layer (render area, viewport and
/// scissor, anchored at the images' top-left texel) and leaves the texels outside it undefined.
/// It is the whole image unless a frame budget renders part of larger images (the walkthrough's
/// `--render-scale`: swapchains stay allocated at the recommended size and the rendered part is
/// submitted as the OpenXR view's imageRect). Shaders see pixel coordinates within the area
/// (gl_FragCoord / extent); the scene depth the volume pass reads is addressed the same way.
struct RenderTargetRef {
  VkImage color = VK_NULL_HANDLE;
  VkImageView color_view = VK_NULL_HANDLE;
  VkFormat color_format = VK_FORMAT_R8G8B8A8_SRGB;
  VkImage depth = VK_NULL_HANDLE;
  VkImageView depth_view = VK_NULL_HANDLE;
  VkFormat depth_format = VK_FORMAT_D32_SFLOAT;
  VkExtent2D extent{0, 0};   ///< the render area's size in pixels (see above), at least 1×1
  std::uint32_t layers = 1;  ///< views in this target (1, or 2 for multiview)
  /// The images' allocated size in pixels, ≥ `extent` on both axes; {0, 0}: equal to `extent`.
  VkExtent2D image_extent{0, 0};

  /// True when the render area lies inside the images.
  [[nodiscard]] bool area_inside_images() const {
    return image_extent.width == 0 ||
           (extent.width <= image_extent.width && extent.height <= image_extent.height);
  }
};

/// Records the copy of mip 0, array layer `layer` of `image` (of `layer_count` layers, in `layout`
/// after work at `stage`/`access`) into `buffer` from texel (0, 0): `extent` texels, rows tightly
/// packed, row 0 at top. The image goes back to `layout`; a host barrier makes the buffer
/// readable once the command buffer has completed. OffscreenTarget's readback and the
/// walkthrough's screenshots (an eye's swapchain image) share it.
void record_layer_readback(VkCommandBuffer cmd, VkImage image, VkImageAspectFlags aspect, std::uint32_t layer,
                           std::uint32_t layer_count, VkExtent2D extent, VkImageLayout layout,
                           VkPipelineStageFlags2 stage, VkAccessFlags2 access, VkBuffer buffer);

/// An owned colour (RGBA8 sRGB) + depth (D32 float, reversed Z) pair of any size and layer count
/// (2 layers: a stereo target for multiview), with readback of one layer.
class OffscreenTarget {
 public:
  OffscreenTarget(VulkanContext& ctx, VkExtent2D extent, std::uint32_t layers = 1);

  [[nodiscard]] RenderTargetRef ref() const;
  [[nodiscard]] VkExtent2D extent() const { return extent_; }

  [[nodiscard]] std::uint32_t layers() const { return layers_; }

  /// Reads one colour layer (after a render has completed) as sRGB-encoded RGBA8, row 0 at top.
  assets::Rgba8Image read_color(std::uint32_t layer = 0);
  /// Reads one depth layer as reversed-Z depth values, row-major, row 0 at top.
  std::vector<float> read_depth(std::uint32_t layer = 0);

 private:
  VulkanContext& ctx_;
  VkExtent2D extent_;
  std::uint32_t layers_;
  Image color_;
  Image depth_;
};

}  // namespace wifixr::render
