// @brief C++ mirror of shaders/include/frame.glsl (std140: only vec4/mat4 members).
#pragma once

#include <cstdint>
#include <glm/mat4x4.hpp>
#include <glm/vec4.hpp>

namespace wifixr::render {

/// Views one pass draws at most (both eyes with multiview).
inline constexpr std::uint32_t kMaxPassViews = 2;

struct ViewUniforms {
  glm::mat4 view_proj;
  glm::mat4 inv_view_proj;
  glm::vec4 eye_enu;
};

struct FrameUniforms {
  ViewUniforms views[kMaxPassViews];
  glm::vec4 sun_dir;
  glm::vec4 sun_color;
  glm::vec4 sky_zenith;
  glm::vec4 sky_horizon;
  glm::vec4 ground_color;
  glm::vec4 params;
};
static_assert(sizeof(ViewUniforms) == 2 * 64 + 16, "must match frame.glsl std140 layout");
static_assert(sizeof(FrameUniforms) == kMaxPassViews * sizeof(ViewUniforms) + 6 * 16,
              "must match frame.glsl");

}  // namespace wifixr::render
