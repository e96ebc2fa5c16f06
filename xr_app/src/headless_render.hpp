// @brief Headless one-frame rendering of a scene to PNG, shared by the `render` and `demo` commands.
#pragma once

#include <filesystem>
#include <glm/vec3.hpp>
#include <optional>

#include "assets/scene/scene.hpp"
#include "common/result.hpp"
#include "ptf/ptf_params.hpp"
#include "ptf/wifi_layers.hpp"
#include "render/scene_renderer.hpp"
#include "render/slice_renderer.hpp"
#include "render/volume_renderer.hpp"

namespace wifixr::app {

struct HeadlessShot {
  glm::vec3 eye_enu_m{0.0f};
  glm::vec3 look_at_enu_m{0.0f};
  float fov_y_deg = 60.0f;
  std::uint32_t width = 1024;
  std::uint32_t height = 1024;
  render::ScenePasses passes;
  std::filesystem::path out_png;
  /// WiFi volume drawn after the scene passes when set (observing; must outlive render_shots).
  const ptf::WifiLayers* layers = nullptr;
  ptf::PtfParams ptf;  ///< validated against `layers` by the caller
  render::MarchMode march = render::MarchMode::kShells;
  /// User PTF drawn instead of the built-in (its parameter values already in `ptf.user`).
  std::optional<ptf::CompiledPtf> user_ptf;
  /// Height slice over `layers` (drawn before the volume when `slice.on`).
  render::SliceSettings slice;
};

/// Renders each shot of `scene` on a standalone (headless) Vulkan device and writes PNGs
/// atomically. Fails with the reason (Vulkan setup, write error); never writes a partial image.
Status render_shots(const assets::Scene& scene, const std::vector<HeadlessShot>& shots, bool validation);

/// Scene manifest to use: `requested` if given, else the bundled default campus (generated on
/// first use into the cache).
Result<std::filesystem::path> scene_or_default(const std::optional<std::filesystem::path>& requested);

}  // namespace wifixr::app
