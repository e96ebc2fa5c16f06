/// @brief The height slice: a horizontal plane over the layers' grid at a chosen height above the
/// ground, coloured by the signal the volume samples there, on the report's colour scale.
///
/// The value at ENU (x, y) on a slice `height_m` above ground is the volume's field
/// `F_i(x, y) − k · height_m` (ptf_params.hpp), read from the volume's own field image
/// (VolumeRenderer::field_view, so a what-if's layers show at once): the strongest shown network
/// there, or one chosen network. Networks the volume hides at that point by its mask (confidence
/// below `mask_confidence_min`, outside the mask polygon) are hidden on the slice too with the
/// hide action, greyed with the grey action. dBm → colour is assets::rssi_colour (the report's
/// "Strongest signal" map), from a 257-texel copy of it (assets::rssi_ramp_texels); a dark
/// contour marks the coverage threshold (the dead-zone limit, the map's colour bar mark).
///
/// One textured quad per pass, depth-tested against the scene (buildings occlude it) and writing
/// depth, so the volume pass after it stops at the slice as at a roof; blended premultiplied at
/// `opacity`. One view or both eyes (multiview, view mask 0b11). Record after the scene passes and
/// before the volume pass; colour COLOR_ATTACHMENT_OPTIMAL and depth DEPTH_ATTACHMENT_OPTIMAL on
/// entry and exit.
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>
#include <limits>
#include <span>

#include "ptf/ptf_params.hpp"
#include "render/frame_ring.hpp"
#include "render/gpu_resources.hpp"
#include "render/render_target.hpp"
#include "render/view.hpp"
#include "render/vk_context.hpp"
#include "render/volume_renderer.hpp"

namespace wifixr::render {

struct SliceSettings {
  bool on = false;
  float height_m = 1.5f;  ///< above PtfParams::ground_z_m (a floor's height by default)
  int network = -1;       ///< −1: the strongest shown network; else that network slot (shown or not)
  float opacity = 0.85f;  ///< 0..1; the map shows through a little by default
  /// The contour's dBm (Requirements::covered_dbm, −67 by default); NaN draws none.
  float threshold_dbm = -67.0f;
};

/// Heights the panel's slider offers (m above ground).
inline constexpr float kSliceMaxHeightM = 30.0f;

class SliceRenderer {
 public:
  /// `ctx` is observed and must outlive the renderer.
  SliceRenderer(VulkanContext& ctx, VkFormat color_format = VK_FORMAT_R8G8B8A8_SRGB,
                VkFormat depth_format = VK_FORMAT_D32_SFLOAT);
  ~SliceRenderer();
  SliceRenderer(const SliceRenderer&) = delete;
  SliceRenderer& operator=(const SliceRenderer&) = delete;

  /// Draws the slice of `volume`'s current layers with `params` (falloff, ground, shown networks,
  /// mask) into `target` (views.size() == target.layers, 1 or 2). Nothing when `settings.on` is
  /// false.
  void record(FrameRing& frames, std::span<const View> views, const RenderTargetRef& target,
              const VolumeRenderer& volume, const ptf::PtfParams& params, const SliceSettings& settings);
  void record(FrameRing& frames, const View& view, const RenderTargetRef& target,
              const VolumeRenderer& volume, const ptf::PtfParams& params, const SliceSettings& settings) {
    record(frames, std::span(&view, 1), target, volume, params, settings);
  }

 private:
  [[nodiscard]] DeviceHandle<VkPipeline> build_pipeline(std::uint32_t view_mask) const;
  VulkanContext& ctx_;
  VkFormat color_format_, depth_format_;
  Image ramp_;  ///< kRssiRampTexels × 1 RGBA8 UNORM holding sRGB bytes (decoded in the shader)
  DeviceHandle<VkSampler> linear_;
  DeviceHandle<VkDescriptorSetLayout> set_layout_;
  DeviceHandle<VkPipelineLayout> layout_;
  DeviceHandle<VkPipeline> pipeline_;  ///< single view; both built on first use
  DeviceHandle<VkPipeline> multiview_pipeline_;
};

}  // namespace wifixr::render
