// @brief Screenshots of the left eye: the file name with the pose, and the copy out of the eye's
// swapchain image.
//
// Where: the scene folder's `screenshots/` (created on the first one). Name:
//   wifixr-YYYYMMDD-HHMMSS-e<east>n<north>u<up>-yaw<deg>.png
// with the head's ENU position in metres (one decimal) and the stage's yaw in whole degrees
// (0 = facing north, counter-clockwise positive, as the trace's yaw_deg), local time; a second
// shot within the same second and place gets "-2", "-3", ... before ".png". The PNG is RGBA8,
// sRGB-encoded as the eye was submitted (alpha 255), the rendered part of the image (the
// imageRect at the current render scale), written atomically (assets::write_png).
#pragma once

#include <ctime>
#include <filesystem>
#include <glm/vec3.hpp>
#include <optional>
#include <string>

#include "common/result.hpp"
#include "render/gpu_resources.hpp"
#include "render/render_target.hpp"
#include "render/vk_context.hpp"

namespace wifixr::app {

/// The file name for a shot taken at `when` with the head at `head_enu_m` and stage yaw `yaw_deg`.
std::string screenshot_name(std::time_t when, glm::vec3 head_enu_m, float yaw_deg);

/// `folder`/name, with "-N" added while that file exists.
std::filesystem::path unused_screenshot_path(const std::filesystem::path& folder, const std::string& name);

/// One pending copy of an eye's image: record() into the frame's commands after the last pass,
/// then, once that frame's commands have completed, write().
class EyeScreenshot {
 public:
  /// Records the copy of `layer` of `target`'s colour (COLOR_ATTACHMENT_OPTIMAL, stays so).
  void record(render::VulkanContext& ctx, VkCommandBuffer cmd, const render::RenderTargetRef& target,
              std::uint32_t layer);
  [[nodiscard]] bool pending() const { return buffer_.has_value(); }
  /// Encodes the copied pixels to `path` (BGRA swizzled to RGBA); the copy is then dropped.
  Status write(const std::filesystem::path& path);

 private:
  std::optional<render::Buffer> buffer_;
  VkExtent2D extent_{};
  bool bgra_ = false;
};

}  // namespace wifixr::app
