// @brief Projection maths: reversed-Z depth mapping and asymmetric FOV edges.
#include <gtest/gtest.h>

#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

#include "render/view.hpp"

using namespace wifixr::render;

TEST(View, ReversedZDepthIsNearOverDistance) {
  const Fov fov = symmetric_fov(90.0f, 1.0f);
  const glm::mat4 p = projection_reversed_z(fov, 0.1f);
  for (float d : {0.1f, 1.0f, 45.0f, 1000.0f}) {
    glm::vec4 c = p * glm::vec4(0, 0, -d, 1);
    EXPECT_NEAR(c.z / c.w, 0.1f / d, 1e-7f);
    EXPECT_NEAR(linear_depth_m(c.z / c.w, 0.1f), d, d * 1e-5f);
  }
}

TEST(View, AsymmetricFovEdgesMapToNdcEdges) {
  const Fov fov{-0.9f, 0.7f, 0.8f, -0.6f};  // a typical left eye: wider outward
  const glm::mat4 p = projection_reversed_z(fov, 0.05f);
  auto ndc = [&](float ax, float ay) {
    glm::vec4 c = p * glm::vec4(std::tan(ax) * 2.0f, std::tan(ay) * 2.0f, -2.0f, 1.0f);
    return glm::vec2(c.x / c.w, c.y / c.w);
  };
  EXPECT_NEAR(ndc(fov.angle_left, 0).x, -1.0f, 1e-5f);
  EXPECT_NEAR(ndc(fov.angle_right, 0).x, 1.0f, 1e-5f);
  EXPECT_NEAR(ndc(0, fov.angle_up).y, -1.0f, 1e-5f);  // Vulkan: up is the top row (y = −1)
  EXPECT_NEAR(ndc(0, fov.angle_down).y, 1.0f, 1e-5f);
}

TEST(View, LookAtPutsTargetOnTheForwardAxis) {
  const View v = look_at_view({10, -50, 30}, {0, 0, 0}, symmetric_fov(60, 1.0f));
  const glm::vec4 t = v.T_view_enu * glm::vec4(0, 0, 0, 1);
  EXPECT_NEAR(t.x, 0.0f, 1e-4f);
  EXPECT_NEAR(t.y, 0.0f, 1e-4f);
  EXPECT_NEAR(-t.z, glm::length(glm::vec3(10, -50, 30)), 1e-3f);
  const View down = look_at_view({0, 0, 100}, {0, 0, 0}, symmetric_fov(60, 1.0f));
  EXPECT_TRUE(std::isfinite(down.T_view_enu[0][0]));
}
