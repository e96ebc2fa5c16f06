// @brief Locomotion: walk distance, snap turn about the head, fly, teleport rules, tabletop scale.
#include <gtest/gtest.h>

#include <cmath>
#include <glm/geometric.hpp>

#include "locomotion.hpp"
#include "test_scenes.hpp"

using namespace wifixr;
using namespace wifixr::app;

namespace {
constexpr float kDt = 1.0f / 90.0f;

glm::vec3 head_enu(const Locomotion& loco, const LocomotionInput& in) {
  return loco.stage().to_enu(XrVector3f{in.head_stage.x, in.head_stage.y, in.head_stage.z});
}
}  // namespace

TEST(Locomotion, FullStickForwardWalksAtWalkSpeedAlongTheHeadsHeading) {
  Locomotion loco({}, nullptr, {});
  LocomotionInput in;
  in.dt_s = kDt;
  in.move = {0.0f, 1.0f};
  const glm::vec3 before = head_enu(loco, in);
  for (int i = 0; i < 90; ++i) loco.update(in);  // one second
  const glm::vec3 moved = head_enu(loco, in) - before;
  EXPECT_NEAR(moved.y, loco.settings().walk_speed_mps, 1e-3f);  // stage forward faces north at yaw 0
  EXPECT_NEAR(moved.x, 0.0f, 1e-4f);
  EXPECT_NEAR(moved.z, 0.0f, 1e-6f);
  // Looking 90° left (west), the same stick walks west.
  in.head_yaw_stage_rad = glm::radians(90.0f);
  const glm::vec3 before_west = head_enu(loco, in);
  for (int i = 0; i < 45; ++i) loco.update(in);
  EXPECT_NEAR((head_enu(loco, in) - before_west).x, -loco.settings().walk_speed_mps / 2.0f, 1e-3f);
}

TEST(Locomotion, SnapTurnTurnsOnceAboutTheHeadAndReArmsAtCentre) {
  Locomotion loco({}, nullptr, {});
  LocomotionInput in;
  in.dt_s = kDt;
  in.head_stage = {0.5f, 1.6f, -0.3f};  // off the stage centre: the turn must pivot here
  const glm::vec3 head_before = head_enu(loco, in);
  in.turn = {1.0f, 0.0f};
  for (int i = 0; i < 20; ++i) loco.update(in);  // held: one snap only
  EXPECT_NEAR(loco.stage().yaw_rad, -glm::radians(30.0f), 1e-5f);
  EXPECT_LT(glm::length(head_enu(loco, in) - head_before), 1e-4f);
  in.turn = {0.0f, 0.0f};
  loco.update(in);
  in.turn = {1.0f, 0.0f};
  loco.update(in);
  EXPECT_NEAR(loco.stage().yaw_rad, -glm::radians(60.0f), 1e-5f);
}

TEST(Locomotion, FlyingClimbsAndNeverGoesUnderground) {
  Locomotion loco({}, nullptr, {});
  LocomotionInput in;
  in.dt_s = kDt;
  in.turn = {0.0f, 1.0f};
  for (int i = 0; i < 90; ++i) loco.update(in);
  EXPECT_NEAR(loco.stage().origin_enu_m.z, loco.settings().fly_speed_mps, 1e-3f);
  in.turn = {0.0f, -1.0f};
  for (int i = 0; i < 300; ++i) loco.update(in);
  EXPECT_EQ(loco.stage().origin_enu_m.z, 0.0f);
}

namespace {
// A 20 m tall building covering x ∈ [10, 30], y ∈ [-10, 10] east of the user.
assets::HeightField one_building() {
  assets::Mesh mesh;
  test::append_box(mesh, {10, -10, 0}, {30, 10, 20}, glm::vec3(0.5f));
  return assets::HeightField(mesh, 0.5f);
}

LocomotionInput aim_east(float elevation_deg) {
  LocomotionInput in;
  in.dt_s = kDt;
  in.teleport_aiming = true;
  in.aim_origin_stage = {0.2f, 1.2f, 0.0f};
  const float e = glm::radians(elevation_deg);
  in.aim_direction_stage = {std::cos(e), std::sin(e), 0.0f};  // stage +x is east
  return in;
}
}  // namespace

TEST(Locomotion, TeleportLandsOnTheGroundWhereTheArcMeetsIt) {
  const auto buildings = one_building();
  Locomotion loco({}, &buildings, {});
  LocomotionInput in = aim_east(-20.0f);  // short, falls before the building
  loco.update(in);
  ASSERT_TRUE(loco.teleport_target().has_value());
  const glm::vec3 target = *loco.teleport_target();
  EXPECT_GT(target.x, 1.0f);
  EXPECT_LT(target.x, 10.0f);
  EXPECT_EQ(target.z, 0.0f);
  EXPECT_GT(loco.teleport_arc().size(), 3u);
  in.teleport_aiming = false;  // release
  loco.update(in);
  const glm::vec3 head = head_enu(loco, in);
  EXPECT_NEAR(head.x, target.x, 1e-3f);  // the head (feet below it) lands on the target
  EXPECT_NEAR(head.y, target.y, 1e-3f);
  EXPECT_NEAR(loco.stage().origin_enu_m.z, 0.0f, 1e-6f);
}

TEST(Locomotion, TeleportIntoABuildingIsRefused) {
  const auto buildings = one_building();
  Locomotion loco({}, &buildings, {});
  LocomotionInput in = aim_east(20.0f);  // a long arc that would come down inside the building
  loco.update(in);
  EXPECT_FALSE(loco.teleport_target().has_value());
  const StageFrame before = loco.stage();
  in.teleport_aiming = false;
  loco.update(in);
  EXPECT_EQ(loco.stage().origin_enu_m, before.origin_enu_m);
  // Without the building the same arc lands on open ground, inside its footprint.
  Locomotion open({}, nullptr, {});
  open.update(aim_east(20.0f));
  ASSERT_TRUE(open.teleport_target().has_value());
  EXPECT_GT(buildings.height_at(open.teleport_target()->x, open.teleport_target()->y), 0.0f);
}

TEST(Locomotion, TabletopScalesTheCampusByTheFactorAndPutsItOnTheTable) {
  const glm::vec3 centre(100.0f, 50.0f, 0.0f);
  Locomotion loco({}, nullptr, centre);
  LocomotionInput in;
  in.dt_s = kDt;
  in.tabletop_pressed = true;
  loco.update(in);
  ASSERT_TRUE(loco.tabletop());
  EXPECT_FLOAT_EQ(loco.stage().scale, loco.settings().tabletop_factor);
  // One stage metre now spans `factor` campus metres, and the campus centre sits on the table.
  const auto& s = loco.settings();
  const glm::vec3 table_stage(0.0f, s.table_height_m, -s.table_distance_m);
  const glm::vec3 on_table = loco.stage().to_enu(XrVector3f{table_stage.x, table_stage.y, table_stage.z});
  EXPECT_LT(glm::length(on_table - centre), 1e-2f);
  const glm::vec3 a = loco.stage().to_enu(XrVector3f{0, 0, 0}), b = loco.stage().to_enu(XrVector3f{1, 0, 0});
  EXPECT_NEAR(glm::length(b - a), s.tabletop_factor, 1e-2f);
  // The stick does not walk the model; pressing again restores the walk, reset the start.
  in.tabletop_pressed = false;
  in.move = {0, 1};
  loco.update(in);
  EXPECT_LT(
      glm::length(loco.stage().to_enu(XrVector3f{table_stage.x, table_stage.y, table_stage.z}) - centre),
      1e-2f);
  in.tabletop_pressed = true;
  in.move = {0, 0};
  loco.update(in);
  EXPECT_FALSE(loco.tabletop());
  EXPECT_FLOAT_EQ(loco.stage().scale, 1.0f);
  in.tabletop_pressed = false;
  in.move = {0, 1};
  for (int i = 0; i < 30; ++i) loco.update(in);
  in.move = {0, 0};
  in.reset_pressed = true;
  loco.update(in);
  EXPECT_EQ(loco.stage().origin_enu_m, glm::vec3(0.0f));
}
