// @brief View/projection construction (reversed-Z infinite, asymmetric FOV).
#include "render/view.hpp"

#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

namespace wifixr::render {

glm::mat4 projection_reversed_z(const Fov& fov, float near_m) {
  const float l = std::tan(fov.angle_left), r = std::tan(fov.angle_right);
  const float u = std::tan(fov.angle_up), d = std::tan(fov.angle_down);
  glm::mat4 p(0.0f);  // glm is column-major: p[column][row]
  p[0][0] = 2.0f / (r - l);
  p[2][0] = (r + l) / (r - l);
  p[1][1] = -2.0f / (u - d);  // Vulkan clip y points down
  p[2][1] = -(u + d) / (u - d);
  p[3][2] = near_m;  // z_clip = near, w_clip = −z_view → depth = near / distance
  p[2][3] = -1.0f;
  return p;
}

Fov symmetric_fov(float fov_y_deg, float aspect) {
  const float half_y = glm::radians(fov_y_deg) * 0.5f;
  const float half_x = std::atan(std::tan(half_y) * aspect);
  return Fov{-half_x, half_x, half_y, -half_y};
}

View make_view(const glm::vec3& eye_enu_m, const glm::quat& orientation_enu_view, const Fov& fov,
               float near_m) {
  View v;
  glm::mat4 T_enu_view = glm::mat4_cast(orientation_enu_view);
  T_enu_view[3] = glm::vec4(eye_enu_m, 1.0f);
  v.T_view_enu = glm::inverse(T_enu_view);
  v.proj = projection_reversed_z(fov, near_m);
  v.eye_enu_m = eye_enu_m;
  v.near_m = near_m;
  return v;
}

View look_at_view(const glm::vec3& eye_enu_m, const glm::vec3& target_enu_m, const Fov& fov, float near_m) {
  const glm::vec3 forward = glm::normalize(target_enu_m - eye_enu_m);
  glm::vec3 up(0.0f, 0.0f, 1.0f);
  if (std::abs(glm::dot(forward, up)) > 0.999f) up = glm::vec3(0.0f, 1.0f, 0.0f);  // looking straight down/up
  View v;
  v.T_view_enu = glm::lookAtRH(eye_enu_m, target_enu_m, up);
  v.proj = projection_reversed_z(fov, near_m);
  v.eye_enu_m = eye_enu_m;
  v.near_m = near_m;
  return v;
}

}  // namespace wifixr::render
