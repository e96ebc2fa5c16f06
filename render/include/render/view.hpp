/// @brief One view to render: camera pose in ENU, asymmetric FOV, reversed-Z infinite projection.
///
/// View space is OpenXR's: +x right, +y up, −z forward, metres. The projection maps it to Vulkan
/// clip space (y down, depth in [0, 1]) with **reversed Z and an infinite far plane**: depth is
/// `near_m / d` where d is the distance along −z, so 1 is at the near plane and 0 at infinity.
/// Depth is cleared to 0 and tested with GREATER_OR_EQUAL. This keeps float depth precise over a
/// kilometre-sized campus.
#pragma once

#include <glm/gtc/quaternion.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

namespace wifixr::render {

/// Field of view as four signed angles from the forward axis, radians (OpenXR's XrFovf:
/// left and down are negative for a centred view).
struct Fov {
  float angle_left = -0.5f;
  float angle_right = 0.5f;
  float angle_up = 0.5f;
  float angle_down = -0.5f;
};

struct View {
  glm::mat4 T_view_enu{1.0f};  ///< ENU metres → view space
  glm::mat4 proj{1.0f};        ///< view space → Vulkan clip space (reversed Z, infinite far)
  glm::vec3 eye_enu_m{0.0f};   ///< camera position in ENU metres
  float near_m = 0.1f;
};

/// Reversed-Z infinite projection for an asymmetric FOV.
glm::mat4 projection_reversed_z(const Fov& fov, float near_m);

/// Symmetric FOV with vertical angle `fov_y_deg` and width/height `aspect`.
Fov symmetric_fov(float fov_y_deg, float aspect);

/// A view from a pose: `orientation` rotates view axes into ENU (T_enu_view's rotation).
View make_view(const glm::vec3& eye_enu_m, const glm::quat& orientation_enu_view, const Fov& fov,
               float near_m = 0.1f);

/// A view at `eye` looking at `target`, with ENU +z as up (looking straight down is handled).
View look_at_view(const glm::vec3& eye_enu_m, const glm::vec3& target_enu_m, const Fov& fov,
                  float near_m = 0.1f);

/// Distance along the view's forward axis for a reversed-Z depth value (inverse of the mapping).
inline float linear_depth_m(float depth, float near_m) {
  return depth > 0.0f ? near_m / depth : 0.0f;
}

}  // namespace wifixr::render
