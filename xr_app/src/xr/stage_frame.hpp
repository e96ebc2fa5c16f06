// @brief Where the user's tracking space stands on the campus: T_enu_stage and pose conversion.
//
// OpenXR reference spaces are y-up (+x right, +y up, −z forward). The stage is placed on the
// campus at `origin_enu_m` (its floor at that height) and turned by `yaw_rad` about ENU +z; the
// stage's −z (forward) faces north when yaw is 0. Locomotion changes only this transform.
#pragma once

#include <glm/gtc/quaternion.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "xr_includes.hpp"

namespace wifixr::app {

struct StageFrame {
  glm::vec3 origin_enu_m{0.0f};
  float yaw_rad = 0.0f;
  float scale = 1.0f;  ///< world units per stage metre (tabletop mode shrinks the campus)

  /// Rotation taking stage axes to ENU axes (yaw included).
  [[nodiscard]] glm::quat R_enu_stage() const {
    // Stage x → east, stage y (up) → ENU z, stage z (backward) → south (−y).
    const glm::mat3 axes(glm::vec3(1, 0, 0), glm::vec3(0, 0, 1), glm::vec3(0, -1, 0));
    return glm::angleAxis(yaw_rad, glm::vec3(0, 0, 1)) * glm::quat_cast(axes);
  }
  /// A stage-space position (metres) → ENU metres.
  [[nodiscard]] glm::vec3 to_enu(const XrVector3f& p) const {
    return origin_enu_m + R_enu_stage() * (glm::vec3(p.x, p.y, p.z) * scale);
  }
  /// A stage-space orientation → the same orientation expressed in ENU.
  [[nodiscard]] glm::quat to_enu(const XrQuaternionf& q) const {
    return R_enu_stage() * glm::quat(q.w, q.x, q.y, q.z);
  }
};

}  // namespace wifixr::app
