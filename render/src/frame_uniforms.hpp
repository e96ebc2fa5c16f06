// @brief C++ mirror of shaders/include/frame.glsl (std140: only vec4/mat4 members).
#pragma once

#include <glm/mat4x4.hpp>
#include <glm/vec4.hpp>

namespace wifixr::render {

struct FrameUniforms {
  glm::mat4 view_proj;
  glm::mat4 inv_view_proj;
  glm::vec4 eye_enu;
  glm::vec4 sun_dir;
  glm::vec4 sun_color;
  glm::vec4 sky_zenith;
  glm::vec4 sky_horizon;
  glm::vec4 ground_color;
  glm::vec4 params;
};
static_assert(sizeof(FrameUniforms) == 2 * 64 + 7 * 16, "must match frame.glsl std140 layout");

}  // namespace wifixr::render
