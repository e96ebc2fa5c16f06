// @brief World grab and comfort logic (no Vulkan): scripted hand tracks → the expected StageFrame;
// the vignette's strength, the teleport fade's phases, snap turn once per flick.
#include <gtest/gtest.h>

#include <cmath>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include "comfort.hpp"
#include "locomotion.hpp"
#include "world_grab.hpp"

using namespace wifixr::app;

namespace {

glm::vec3 enu(const StageFrame& s, glm::vec3 p) {
  return s.to_enu(XrVector3f{p.x, p.y, p.z});
}

StageFrame some_stage() {
  StageFrame s;
  s.origin_enu_m = {120.0f, -40.0f, 0.0f};
  s.yaw_rad = glm::radians(25.0f);
  s.scale = 40.0f;
  return s;
}

}  // namespace

TEST(WorldGrab, OneHandMovesTheWorldWithTheHand) {
  const StageFrame start = some_stage();
  const glm::vec3 from{0.1f, 1.2f, -0.4f}, to{0.4f, 1.0f, -0.2f};
  const StageFrame s = grab_one_hand(start, from, to);
  EXPECT_FLOAT_EQ(s.scale, start.scale);
  EXPECT_FLOAT_EQ(s.yaw_rad, start.yaw_rad);
  EXPECT_LT(glm::length(enu(s, to) - enu(start, from)), 1e-3f) << "the held point stays in the hand";
}

TEST(WorldGrab, TwoHandsScaleTurnAndKeepTheMidpoint) {
  const StageFrame start = some_stage();
  const glm::vec3 a0{-0.2f, 1.2f, -0.4f}, b0{0.2f, 1.2f, -0.4f};  // 0.4 m apart, along +x
  // Apart to 0.8 m and turned 30° counter-clockwise seen from above (about STAGE +y).
  const float t = glm::radians(30.0f);
  const glm::vec3 m{0.05f, 1.3f, -0.5f};
  const glm::vec3 half = 0.4f * glm::vec3(std::cos(t), 0.0f, -std::sin(t));
  const StageFrame s = grab_two_hands(start, a0, b0, m - half, m + half, 1.0f, 500.0f);
  EXPECT_NEAR(s.scale, start.scale / 2.0f, 1e-4f) << "hands twice as far apart: the world twice as big";
  EXPECT_NEAR(glm::degrees(s.yaw_rad), glm::degrees(start.yaw_rad) - 30.0f, 1e-3f);
  EXPECT_LT(glm::length(enu(s, m) - enu(start, 0.5f * (a0 + b0))), 1e-2f)
      << "the midpoint's world point stays";
  // The world turned with the hands: the ENU direction under the hands is the same as before.
  const glm::vec3 before = glm::normalize(enu(start, b0) - enu(start, a0));
  const glm::vec3 after = glm::normalize(enu(s, m + half) - enu(s, m - half));
  EXPECT_GT(glm::dot(before, after), 0.9999f);
}

TEST(WorldGrab, ScaleIsClampedBetweenLifeSizeAndTheTable) {
  const StageFrame start = some_stage();
  const glm::vec3 a0{-0.2f, 1.2f, -0.4f}, b0{0.2f, 1.2f, -0.4f};
  const StageFrame big =
      grab_two_hands(start, a0, b0, a0 * glm::vec3(500, 1, 1), b0 * glm::vec3(500, 1, 1), 1.0f, 500.0f);
  EXPECT_FLOAT_EQ(big.scale, 1.0f);
  const StageFrame small =
      grab_two_hands(start, a0, b0, a0 * glm::vec3(0.05f, 1, 1), b0 * glm::vec3(0.05f, 1, 1), 1.0f, 500.0f);
  EXPECT_FLOAT_EQ(small.scale, 500.0f);
  EXPECT_LT(glm::length(enu(small, glm::vec3(0, 1.2f, -0.4f)) - enu(start, glm::vec3(0, 1.2f, -0.4f))), 1e-2f)
      << "clamped, the midpoint still stays";
}

TEST(WorldGrab, AScriptedPairOfTracksThroughLocomotion) {
  // 30 frames: both grips down at frame 5; the hands move apart (0.4 → 0.6 m) and turn 20°.
  StageFrame start;
  start.origin_enu_m = {10.0f, 20.0f, 0.0f};
  Locomotion loco(start, nullptr, {0, 0, 0});
  loco.update({.dt_s = 1 / 90.0f, .tabletop_pressed = true});  // onto the table: scale 500
  const StageFrame table = loco.stage();
  ASSERT_FLOAT_EQ(table.scale, 500.0f);
  const glm::vec3 centre{0.0f, 1.1f, -0.5f};
  auto hands = [&](float k) {  // k: 0 at the grab, 1 at the end
    const float t = glm::radians(20.0f) * k, half = 0.2f + 0.1f * k;
    return std::pair(centre - half * glm::vec3(std::cos(t), 0, -std::sin(t)),
                     centre + half * glm::vec3(std::cos(t), 0, -std::sin(t)));
  };
  for (int f = 5; f < 30; ++f) {
    LocomotionInput in{.dt_s = 1 / 90.0f};
    const auto [a, b] = hands(float(f - 5) / 24.0f);
    in.grab = {{true, true}, {a, b}};
    loco.update(in);
    EXPECT_TRUE(loco.grabbing());
  }
  EXPECT_NEAR(loco.stage().scale, 500.0f / 1.5f, 0.05f);
  EXPECT_NEAR(glm::degrees(loco.stage().yaw_rad), glm::degrees(table.yaw_rad) - 20.0f, 1e-2f);
  EXPECT_LT(glm::length(enu(loco.stage(), centre) - enu(table, centre)), 0.05f);
  EXPECT_TRUE(loco.tabletop()) << "a grab on the table stays on the table";
  loco.update({.dt_s = 1 / 90.0f});  // released
  EXPECT_FALSE(loco.grabbing());
  loco.update({.dt_s = 1 / 90.0f, .tabletop_pressed = true});
  EXPECT_FLOAT_EQ(loco.stage().scale, 1.0f) << "back to the walking frame";
}

TEST(WorldGrab, ChangingHandsReanchorsWithoutAJump) {
  WorldGrab g;
  StageFrame s = some_stage();
  GrabHands h;
  h.held[0] = true;
  h.position_stage[0] = {0.0f, 1.0f, -0.3f};
  g.update(h, s, 1.0f, 500.0f);
  h.position_stage[0] = {0.1f, 1.0f, -0.3f};
  g.update(h, s, 1.0f, 500.0f);
  const StageFrame before = s;
  h.held[1] = true;  // the second hand joins: no change this frame
  h.position_stage[1] = {0.5f, 1.0f, -0.3f};
  g.update(h, s, 1.0f, 500.0f);
  EXPECT_LT(glm::length(s.origin_enu_m - before.origin_enu_m), 1e-3f);
  EXPECT_FLOAT_EQ(s.scale, before.scale);
}

TEST(Comfort, VignetteFollowsSpeedAndIsNoneAtRest) {
  ComfortSettings c;
  EXPECT_EQ(vignette_strength({}, c), 0.0f);
  EXPECT_NEAR(vignette_strength({.linear_mps = 1.5f}, c), 0.35f, 1e-5f);
  EXPECT_NEAR(vignette_strength({.linear_mps = 30.0f}, c), 0.7f, 1e-5f);
  EXPECT_NEAR(vignette_strength({.angular_dps = 45.0f}, c), 0.35f, 1e-5f);
  c.vignette = false;
  EXPECT_EQ(vignette_strength({.linear_mps = 3.0f}, c), 0.0f);
}

TEST(Comfort, LocomotionReportsSmoothMotionOnly) {
  Locomotion loco(StageFrame{}, nullptr, {0, 0, 0});
  loco.update({.dt_s = 0.01f, .move = {0.0f, 1.0f}});
  EXPECT_FLOAT_EQ(loco.motion().linear_mps, 3.0f);
  loco.update({.dt_s = 0.01f});
  EXPECT_FLOAT_EQ(loco.motion().linear_mps, 0.0f);
  loco.update({.dt_s = 0.01f, .turn = {1.0f, 0.0f}});  // a snap turn: no vignette
  EXPECT_FLOAT_EQ(loco.motion().angular_dps, 0.0f);
}

TEST(Comfort, SnapTurnOncePerFlick) {
  Locomotion loco(StageFrame{}, nullptr, {0, 0, 0});
  for (int f = 0; f < 20; ++f) loco.update({.dt_s = 0.011f, .turn = {1.0f, 0.0f}});  // held right
  EXPECT_NEAR(glm::degrees(loco.stage().yaw_rad), -30.0f, 1e-3f) << "one turn for one held flick";
  loco.update({.dt_s = 0.011f, .turn = {0.5f, 0.0f}});  // not back near the centre: still one
  loco.update({.dt_s = 0.011f, .turn = {1.0f, 0.0f}});
  EXPECT_NEAR(glm::degrees(loco.stage().yaw_rad), -30.0f, 1e-3f);
  loco.update({.dt_s = 0.011f, .turn = {0.1f, 0.0f}});  // re-armed
  loco.update({.dt_s = 0.011f, .turn = {-1.0f, 0.0f}});
  EXPECT_NEAR(glm::degrees(loco.stage().yaw_rad), 0.0f, 1e-3f);
}

TEST(Comfort, TeleportFadesOutJumpsOnBlackAndFadesIn) {
  TeleportFade fade;
  LocomotionInput in{.dt_s = 0.01f, .teleport_aiming = true};
  fade.filter(in, true, true);
  EXPECT_TRUE(in.teleport_aiming);
  int frames_out = 0;
  for (;; ++frames_out) {
    LocomotionInput f = {.dt_s = 0.01f, .teleport_aiming = false};
    fade.filter(f, true, true);
    if (!f.teleport_aiming) {
      fade.after_update({.teleported = true});
      break;
    }
    fade.after_update({});
    ASSERT_LT(frames_out, 100);
  }
  EXPECT_NEAR(frames_out, 14, 1) << "the release is held back for 150 ms";
  EXPECT_FLOAT_EQ(fade.fade(), 1.0f) << "the jump lands on a black frame";
  LocomotionInput f{.dt_s = 0.075f};
  fade.filter(f, false, true);
  EXPECT_NEAR(fade.fade(), 0.5f, 1e-4f);
  fade.filter(f, false, true);
  EXPECT_EQ(fade.fade(), 0.0f);
}
