/// @brief Where a view is drawn: colour + depth images (non-owning refs) and an owning offscreen target.
#pragma once

#include <cstdint>
#include <vector>

#include <vulkan/vulkan.h>

#include "assets/scene/map_image.hpp"
#include "render/gpu_resources.hpp"
#include "render/vk_context.hpp"

namespace wifixr::render {

/// Observing references to the images one view renders into (an offscreen target's, or a
/// swapchain's). Layouts on entry are UNDEFINED (contents are cleared); on exit colour is
/// COLOR_ATTACHMENT_OPTIMAL and depth DEPTH_ATTACHMENT_OPTIMAL.
struct RenderTargetRef {
  VkImage color = VK_NULL_HANDLE;
  VkImageView color_view = VK_NULL_HANDLE;
  VkFormat color_format = VK_FORMAT_R8G8B8A8_SRGB;
  VkImage depth = VK_NULL_HANDLE;
  VkImageView depth_view = VK_NULL_HANDLE;
  VkFormat depth_format = VK_FORMAT_D32_SFLOAT;
  VkExtent2D extent{0, 0};
};

/// An owned colour (RGBA8 sRGB) + depth (D32 float, reversed Z) pair of any size, with readback.
class OffscreenTarget {
 public:
  OffscreenTarget(VulkanContext& ctx, VkExtent2D extent);

  [[nodiscard]] RenderTargetRef ref() const;
  [[nodiscard]] VkExtent2D extent() const { return extent_; }

  /// Reads the colour image (after a render has completed) as sRGB-encoded RGBA8, row 0 at top.
  assets::Rgba8Image read_color();
  /// Reads the depth image as reversed-Z depth values, row-major, row 0 at top.
  std::vector<float> read_depth();

 private:
  VulkanContext& ctx_;
  VkExtent2D extent_;
  Image color_;
  Image depth_;
};

}  // namespace wifixr::render
