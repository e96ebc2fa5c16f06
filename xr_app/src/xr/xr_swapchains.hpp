// @brief The eyes' swapchains, handed to the renderer as render targets.
//
// Multiview: one colour (+ depth) swapchain whose array layer i is view i. Per view: one
// swapchain (+ depth) per view. Swapchains are allocated at the runtime's recommended size; a
// render scale picks the part drawn from the top-left corner, which is also what each view
// submits as its imageRect. Without a D32 depth swapchain the depth images are our own.
#pragma once

#include <cstdint>
#include <vector>

#include "common/result.hpp"
#include "render/gpu_resources.hpp"
#include "render/render_target.hpp"
#include "render/vk_context.hpp"
#include "xr_handles.hpp"
#include "xr_includes.hpp"
#include "xr_program.hpp"

namespace wifixr::app {

/// One OpenXR swapchain, its Vulkan images and one 2D-array view per image (destroyed first).
struct Swapchain {
  SwapchainOwner handle;
  VkFormat format = VK_FORMAT_UNDEFINED;
  VkExtent2D extent{};       ///< allocated size in pixels
  std::uint32_t layers = 1;  ///< 2: a multiview swapchain, layer i = view i
  std::vector<VkImage> images;
  std::vector<render::DeviceHandle<VkImageView>> views;
};

class EyeSwapchains {
 public:
  /// Picks an sRGB RGBA/BGRA colour format and the stereo path (`automatic`: multiview when the
  /// views share one size and the driver's multiview is reliable), prints the "Stereo:" line,
  /// and creates the swapchains (colour images are also transfer sources: screenshots and the
  /// spectator window copy the left eye). Errors: no sRGB format, multiview asked for views that
  /// differ.
  static Result<EyeSwapchains> create(XrSession session, render::VulkanContext& ctx,
                                      const std::vector<XrViewConfigurationView>& views, StereoPath stereo,
                                      bool print_progress);

  [[nodiscard]] bool multiview() const { return multiview_; }
  [[nodiscard]] VkFormat color_format() const { return color_format_; }
  [[nodiscard]] std::size_t count() const { return color_.size(); }
  /// The allocated size of the first colour swapchain ({0, 0} before any exists).
  [[nodiscard]] VkExtent2D full_extent() const {
    return color_.empty() ? VkExtent2D{0, 0} : color_[0].extent;
  }

  /// Acquires and waits for the next image of every swapchain (colour and depth).
  Status acquire();
  /// Swapchain `s`'s acquired images as the renderer's target, drawn at `render_scale`.
  [[nodiscard]] render::RenderTargetRef target(std::size_t s, float render_scale) const;
  /// Records the depth image's return to the layout OpenXR hands it out in (runtime depth only).
  void hand_back_depth(VkCommandBuffer cmd, const render::RenderTargetRef& target) const;
  /// Releases the acquired images (after the frame's commands were submitted).
  Status release();

  /// The projection layer's views for `views` (poses and fovs as located), each naming its
  /// swapchain, layer and drawn rect; with `depth_layer` and depth swapchains, a chained
  /// XrCompositionLayerDepthInfoKHR each (reversed Z, infinite far plane: nearZ = +∞,
  /// farZ = `near_m`). `depth_infos` must outlive the submission.
  void projection_views(const std::vector<XrView>& views, float render_scale, bool depth_layer, float near_m,
                        std::vector<XrCompositionLayerProjectionView>& proj_views,
                        std::vector<XrCompositionLayerDepthInfoKHR>& depth_infos) const;

 private:
  EyeSwapchains() = default;
  Status create_all(XrSession session, render::VulkanContext& ctx,
                    const std::vector<XrViewConfigurationView>& views, bool depth_swapchain);

  bool multiview_ = false;
  VkFormat color_format_ = VK_FORMAT_UNDEFINED;
  std::vector<Swapchain> color_, depth_;  ///< depth_ empty: the runtime offers no D32 swapchain
  std::vector<render::Image> own_depth_;  ///< then these, one per colour swapchain
  std::vector<std::uint32_t> color_index_, depth_index_;  ///< the acquired images
};

}  // namespace wifixr::app
