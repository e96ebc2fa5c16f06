// @brief The walkthrough's `--volume-resolution auto` rule (render::walking_shells_mode): half
// resolution while any eye is inside the volume box (the grid's rectangle and [box_bottom_m,
// box_top_m]), one ray per pixel when every eye is outside it, on any of its six sides.
#include <gtest/gtest.h>

#include <array>

#include "ptf/analytic_layers.hpp"
#include "render/view.hpp"
#include "render/volume_renderer.hpp"

using namespace wifixr;

namespace {

render::View eye_at(glm::vec3 eye) {
  return render::look_at_view(eye, eye + glm::vec3(10.0f, 3.0f, -1.0f), render::symmetric_fov(90.0f, 1.0f));
}

}  // namespace

TEST(WalkingShellsMode, HalfWhileAnEyeIsInsideTheBoxElseOneRayPerPixel) {
  const auto layers = ptf::make_analytic_layers({{"a", 1, {1, 1, 1}, {{{0.0f, 0.0f}, -30.0f, 2.7f}}}},
                                                {-100.0f, -50.0f}, {100.0f, 50.0f}, 5.0f);
  ptf::PtfParams params;
  params.box_bottom_m = 0.0f;
  params.box_top_m = 40.0f;
  const auto mode = [&](std::initializer_list<glm::vec3> eyes) {
    std::vector<render::View> views;
    for (const glm::vec3& e : eyes) views.push_back(eye_at(e));
    return render::walking_shells_mode(views, layers, params);
  };
  const glm::vec3 walking{20.0f, -10.0f, 1.7f};
  EXPECT_EQ(mode({walking, walking + glm::vec3(0.064f, 0.0f, 0.0f)}), render::MarchMode::kShellsHalf);
  EXPECT_EQ(mode({{-99.0f, 49.0f, 39.0f}}), render::MarchMode::kShellsHalf);  // a corner, inside
  // Outside on each side: above the top, below the bottom, beyond x and y at either end.
  for (const glm::vec3 out : std::array<glm::vec3, 6>{{{0.0f, 0.0f, 41.0f},
                                                       {0.0f, 0.0f, -1.0f},
                                                       {101.0f, 0.0f, 2.0f},
                                                       {-101.0f, 0.0f, 2.0f},
                                                       {0.0f, 51.0f, 2.0f},
                                                       {0.0f, -51.0f, 2.0f}}})
    EXPECT_EQ(mode({out, out + glm::vec3(0.0f, 0.0f, 0.5f)}), render::MarchMode::kShells)
        << out.x << "," << out.y << "," << out.z;
  // One eye in is enough (a head straddling the box's top face).
  EXPECT_EQ(mode({{0.0f, 0.0f, 40.5f}, {0.0f, 0.0f, 39.5f}}), render::MarchMode::kShellsHalf);
}
