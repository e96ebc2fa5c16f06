/// @brief Comfort pass: the locomotion vignette and the teleport fade, drawn last in every eye.
///
/// One full-target quad per pass, premultiplied black over whatever the earlier passes drew
/// (scene, volume, panel): alpha = max(fade, vignette · smoothstep(inner, outer, r)), where r is
/// the distance in NDC from the pixel to the view's centre (where the eye's forward axis meets
/// the image; off the image centre for asymmetric fields of view), measured round in pixels and
/// in units of the longer half-side (NDC x scaled by the aspect, then divided by max(aspect, 1)).
/// Inside kVignetteInner (0.45) the vignette leaves pixels exactly as they were; from
/// kVignetteOuter (1.1, near the corners) on it is at full strength.
///
/// Drawn after the panel pass on purpose: the vignette and fade are about the user's view, not
/// the world, so the panel (world-locked, and in view while walking with it open) is darkened
/// with everything else, and a fade hides every layer of the jump. No depth attachment; one
/// view, or both eyes of a 2-layer target in one VK_KHR_multiview pass (gl_ViewIndex).
#pragma once

#include <vulkan/vulkan.h>

#include <span>

#include "render/frame_ring.hpp"
#include "render/gpu_resources.hpp"
#include "render/render_target.hpp"
#include "render/view.hpp"
#include "render/vk_context.hpp"

namespace wifixr::render {

/// The pass's two strengths, each in [0, 1]; both 0: nothing is recorded.
struct ComfortShade {
  float vignette = 0.0f;  ///< black at the edge of the view (the ring's outer part)
  float fade = 0.0f;      ///< black over the whole view
  [[nodiscard]] bool visible() const { return vignette > 0.0f || fade > 0.0f; }
};

/// The vignette's ring in NDC radii (see the header comment); the shader uses the same values.
inline constexpr float kVignetteInner = 0.45f, kVignetteOuter = 1.1f;

/// The point of the image (NDC, x right, y down) the view's forward axis passes through.
glm::vec2 view_centre_ndc(const View& view);

class ComfortRenderer {
 public:
  ComfortRenderer(VulkanContext& ctx, VkFormat color_format);

  /// Draws `shade` into `target`'s colour (COLOR_ATTACHMENT_OPTIMAL on entry and exit), one view
  /// per target layer (views.size() == target.layers, 1 or 2). Nothing when !shade.visible().
  void record(FrameRing& frames, std::span<const View> views, const RenderTargetRef& target,
              ComfortShade shade);

 private:
  VulkanContext& ctx_;
  VkFormat color_format_;
  DeviceHandle<VkDescriptorSetLayout> set_layout_;  ///< empty
  DeviceHandle<VkPipelineLayout> layout_;
  DeviceHandle<VkPipeline> pipeline_;            ///< single view
  DeviceHandle<VkPipeline> multiview_pipeline_;  ///< view mask 0b11, built on first use

  [[nodiscard]] DeviceHandle<VkPipeline> build_pipeline(std::uint32_t view_mask) const;
};

}  // namespace wifixr::render
