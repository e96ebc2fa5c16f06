/// @brief In-world overlay: Dear ImGui draw data rendered into an atlas texture, then drawn as
/// depth-tested quads (the panel, the probe label) plus solid quads (laser beam, hit marker) in
/// every eye's view.
///
/// Why not an OpenXR quad layer: the simulator's captures and window show only the projection
/// layer, and an in-world quad behaves the same on every runtime (occluded by buildings, in the
/// per-eye depth the runtime receives).
///
/// Two steps per frame, both on the FrameRing's current command buffer:
///  1. `record_atlas(frames, draw_data)` once, outside any rendering: ImGui's Vulkan backend
///     (1.86, which needs a VkRenderPass) draws into the atlas through our own render pass; the
///     atlas ends SHADER_READ_ONLY_OPTIMAL. Call it at most once per frame: the backend rotates
///     its vertex buffers over `frames_in_flight` calls.
///  2. `record(frames, views, target, quads)` per pass after the volume pass: one view, or both
///     eyes of a 2-layer target in one VK_KHR_multiview pass (each eye's matrix indexed by
///     gl_ViewIndex). Eye matrices go to the frame ring's uniform arena, quads are push
///     constants; reversed-Z depth test against the eye's depth, premultiplied-alpha blending,
///     no depth write.
///
/// Atlas: RGBA8 UNORM holding ImGui's sRGB-encoded colours, premultiplied (cleared to transparent);
/// the shader decodes to linear before writing to the sRGB target. Coordinates: ENU metres.
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include <span>

#include "render/frame_ring.hpp"
#include "render/gpu_resources.hpp"
#include "render/render_target.hpp"
#include "render/view.hpp"
#include "render/vk_context.hpp"

struct ImDrawData;
struct ImGuiContext;

namespace wifixr::render {

/// A parallelogram in the world: corner + s·right + t·down for s, t in [0, 1] (ENU metres).
/// Textured quads map (s, t) to the atlas rectangle uv_min..uv_max (0..1, v down); solid
/// quads are `color` (linear RGB) at `alpha` (1: opaque), optionally cut to the ellipse
/// inscribed in the parallelogram (`disc`: a flat quad on the ground becomes a disc).
struct OverlayQuad {
  glm::vec3 corner_enu_m{0.0f};
  glm::vec3 right_enu_m{1.0f, 0.0f, 0.0f};
  glm::vec3 down_enu_m{0.0f, 0.0f, -1.0f};
  bool textured = false;
  glm::vec4 uv{0.0f, 0.0f, 1.0f, 1.0f};  ///< (u_min, v_min, u_max, v_max)
  glm::vec3 color{1.0f};                 ///< solid quads' colour; multiplies textured ones
  float alpha = 1.0f;                    ///< solid quads only
  bool disc = false;                     ///< solid quads only
};

/// A ribbon `width_m` wide from `from` to `to`, turned to face `eye` (a laser beam).
OverlayQuad facing_ribbon(glm::vec3 from_enu_m, glm::vec3 to_enu_m, float width_m, glm::vec3 eye_enu_m,
                          glm::vec3 color);
/// A square of side `size_m` centred on `centre`, facing `eye`, upright (ENU +z up) where possible.
OverlayQuad facing_square(glm::vec3 centre_enu_m, float size_m, glm::vec3 eye_enu_m, glm::vec3 color);

class OverlayRenderer {
 public:
  /// `imgui`: the context whose draw data this renders (its font atlas must be built); observed,
  /// must outlive this. `atlas_extent`: the ImGui display size in pixels.
  OverlayRenderer(VulkanContext& ctx, ImGuiContext* imgui, VkExtent2D atlas_extent, VkFormat color_format,
                  VkFormat depth_format, std::uint32_t frames_in_flight);
  ~OverlayRenderer();
  OverlayRenderer(const OverlayRenderer&) = delete;
  OverlayRenderer& operator=(const OverlayRenderer&) = delete;

  /// Clears the atlas and draws `draw_data` into it (see the header comment).
  void record_atlas(FrameRing& frames, ImDrawData* draw_data);

  /// Draws `quads` into `target` (colour COLOR_ATTACHMENT_OPTIMAL, depth DEPTH_ATTACHMENT_OPTIMAL
  /// on entry and exit), one view per target layer (views.size() == target.layers, 1 or 2).
  /// Textured quads need a record_atlas() earlier in the same frame.
  void record(FrameRing& frames, std::span<const View> views, const RenderTargetRef& target,
              std::span<const OverlayQuad> quads);
  void record(FrameRing& frames, const View& view, const RenderTargetRef& target,
              std::span<const OverlayQuad> quads) {
    record(frames, std::span(&view, 1), target, quads);
  }

  [[nodiscard]] VkExtent2D atlas_extent() const { return extent_; }
  /// The atlas image (SHADER_READ_ONLY_OPTIMAL after record_atlas), for tests.
  [[nodiscard]] VkImage atlas_image() const { return atlas_.get(); }

 private:
  VulkanContext& ctx_;
  ImGuiContext* imgui_;
  VkExtent2D extent_;
  Image atlas_;
  DeviceHandle<VkRenderPass> render_pass_;
  DeviceHandle<VkFramebuffer> framebuffer_;
  DeviceHandle<VkDescriptorPool> pool_;
  DeviceHandle<VkSampler> sampler_;
  DeviceHandle<VkDescriptorSetLayout> set_layout_;
  DeviceHandle<VkPipelineLayout> layout_;
  DeviceHandle<VkPipeline> pipeline_;            ///< single view
  DeviceHandle<VkPipeline> multiview_pipeline_;  ///< view mask 0b11, built on first use
  VkFormat color_format_, depth_format_;
  bool backend_ready_ = false;

  [[nodiscard]] DeviceHandle<VkPipeline> build_pipeline(std::uint32_t view_mask) const;
};

}  // namespace wifixr::render
