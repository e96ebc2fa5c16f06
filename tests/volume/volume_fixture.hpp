/// @brief Helpers for volume GPU tests: render scene + volume into an offscreen target and read it back.
#pragma once

#include <vector>

#include "assets/scene/scene.hpp"
#include "ptf/ptf_reference.hpp"
#include "render/frame_ring.hpp"
#include "render/render_target.hpp"
#include "render/scene_renderer.hpp"
#include "render/volume_renderer.hpp"

namespace wifixr::test {

/// Scene passes (`passes`) then the volume pass (unless `volume` is null); returns colour (sRGB RGBA8).
/// Use one FrameRing for the whole life of `scene`: SceneRenderer caches descriptor sets by the
/// ring's uniform buffer handle, which a new ring could reuse.
inline assets::Rgba8Image render_volume_frame(render::VulkanContext& ctx, render::FrameRing& frames,
                                              render::SceneRenderer& scene, render::VolumeRenderer* volume,
                                              const render::View& view, VkExtent2D extent,
                                              const ptf::PtfParams& params, render::MarchMode mode,
                                              const render::ScenePasses& passes = {}) {
  render::OffscreenTarget target(ctx, extent);
  frames.begin();
  scene.record(frames, view, target.ref(), passes);
  if (volume) volume->record(frames, view, target.ref(), params, mode);
  frames.submit();
  frames.wait_all();
  return target.read_color();
}

inline ptf::CpuView cpu_view(const render::View& v) {
  ptf::CpuView c;
  c.inv_view_proj = glm::inverse(v.proj * v.T_view_enu);
  c.eye_enu_m = v.eye_enu_m;
  const glm::mat3 R(v.T_view_enu);
  c.forward_enu = -glm::vec3(R[0][2], R[1][2], R[2][2]);
  c.near_m = v.near_m;
  return c;
}

inline std::uint8_t to_srgb8(float linear) {
  linear = std::clamp(linear, 0.0f, 1.0f);
  const float s = linear <= 0.0031308f ? linear * 12.92f : 1.055f * std::pow(linear, 1.0f / 2.4f) - 0.055f;
  return std::uint8_t(std::lround(s * 255.0f));
}

}  // namespace wifixr::test
