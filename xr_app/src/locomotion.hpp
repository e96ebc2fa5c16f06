// @brief Moving the user over the campus: smooth walk, snap/smooth turn, fly, teleport, tabletop, reset.
//
// Pure logic over StageFrame (T_enu_stage); no OpenXR calls, so it is unit-tested directly. All
// inputs are in STAGE space (OpenXR y-up metres) as the runtime reports them; outputs in ENU.
#pragma once

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <optional>
#include <vector>

#include "assets/scene/height_field.hpp"
#include "world_grab.hpp"
#include "xr/stage_frame.hpp"

namespace wifixr::app {

struct LocomotionSettings {
  float walk_speed_mps = 3.0f;  ///< at full thumbstick deflection
  float fly_speed_mps = 4.0f;
  float snap_turn_deg = 30.0f;
  bool smooth_turn = false;
  float smooth_turn_deg_per_s = 90.0f;
  float teleport_launch_mps = 12.0f;  ///< arc launch speed along the aim ray
  float tabletop_factor = 500.0f;     ///< campus metres per stage metre in tabletop mode (1 km → 2 m)
  float table_height_m = 0.9f;        ///< table top above the stage floor
  float table_distance_m = 0.9f;      ///< table centre in front of the head
  float max_altitude_m = 600.0f;
};

/// One frame's controls. Sticks in [−1, 1]; `*_pressed` are true on the frame the button went down.
struct LocomotionInput {
  float dt_s = 0.0f;
  glm::vec2 move{0.0f};              ///< left stick: y forward, x right (head-yaw relative)
  glm::vec2 turn{0.0f};              ///< right stick: x turns, y flies up/down
  bool teleport_aiming = false;      ///< held: show the arc; on release, jump to its target
  glm::vec3 aim_origin_stage{0.0f};  ///< the aiming controller's ray, STAGE space
  glm::vec3 aim_direction_stage{0.0f, 0.0f, -1.0f};
  bool tabletop_pressed = false;
  bool reset_pressed = false;
  glm::vec3 head_stage{0.0f, 1.65f, 0.0f};  ///< head position, STAGE space
  float head_yaw_stage_rad = 0.0f;          ///< head yaw about STAGE +y
  GrabHands grab;                           ///< the grips (world_grab.hpp)
};

/// A walking stage (scale 1, `current`'s yaw) that puts a head standing at `head_stage` (STAGE
/// space, yaw `head_yaw_stage_rad` about +y) `distance_m` from `target_enu_m` horizontally,
/// looking at it along its present compass heading, with the floor at the target's height: "go
/// to" a pin. From tabletop mode the heading is the one the head has in the model.
StageFrame stage_facing(const StageFrame& current, glm::vec3 target_enu_m, glm::vec3 head_stage,
                        float head_yaw_stage_rad, float distance_m = 3.0f);

/// What this frame's update did to the user's view, for the comfort vignette and fade.
struct LocomotionMotion {
  float linear_mps = 0.0f;   ///< smooth walk + fly speed, stage metres per second
  float angular_dps = 0.0f;  ///< smooth turn rate, degrees per second (snap turns: 0)
  bool teleported = false;   ///< a teleport landed this frame
};

/// Order within update(): reset, tabletop toggle, world grab (while a grip is held it owns the
/// frame: no walk, turn, fly or teleport; it works at any scale, on the table too, between 1:1
/// and `tabletop_factor`), then (walking mode only) walk, turn, fly and teleport. Walking and
/// flying speeds are stage metres per second (campus metres × scale). A teleport lands at 1:1
/// wherever a grab had scaled the world. Tabletop's toggle back returns to the frame saved when
/// it was entered (a grab on the table is forgotten); reset returns to the start at 1:1.
class Locomotion {
 public:
  /// `buildings` (observed, may be null) rejects teleports into buildings; `campus_centre_enu`
  /// is what tabletop mode puts on the table.
  Locomotion(const StageFrame& start, const assets::HeightField* buildings, glm::vec3 campus_centre_enu,
             LocomotionSettings settings = {});

  void update(const LocomotionInput& in);

  [[nodiscard]] const StageFrame& stage() const { return stage_; }
  [[nodiscard]] bool tabletop() const { return saved_.has_value(); }
  /// Where a release would land (ENU, on the ground), while aiming at a valid spot.
  [[nodiscard]] const std::optional<glm::vec3>& teleport_target() const { return target_; }
  /// The arc's sample points (ENU), while aiming; for drawing.
  [[nodiscard]] const std::vector<glm::vec3>& teleport_arc() const { return arc_; }
  [[nodiscard]] const LocomotionSettings& settings() const { return settings_; }
  /// Snap vs smooth turn and the snap angle (the user's comfort settings) may change between frames.
  void set_turning(bool smooth, float snap_deg) {
    settings_.smooth_turn = smooth;
    settings_.snap_turn_deg = snap_deg;
  }
  [[nodiscard]] const LocomotionMotion& motion() const { return motion_; }
  [[nodiscard]] bool grabbing() const { return grab_.active(); }

  /// The walking frame tabletop mode returns to (set only while in tabletop mode).
  [[nodiscard]] const std::optional<StageFrame>& walking_frame() const { return saved_; }

  /// Puts the stage at `stage` at once (Review tab: go to a pin, jump back to a viewpoint); with
  /// `walking`, in tabletop mode returning to that walking frame, else walking. Any teleport aim
  /// is dropped.
  void jump_to(const StageFrame& stage, const std::optional<StageFrame>& walking = std::nullopt);

 private:
  void turn_about_head(float delta_rad, const glm::vec3& head_stage);
  void trace_arc(const LocomotionInput& in);

  StageFrame start_, stage_;
  std::optional<StageFrame> saved_;  ///< the walking frame while in tabletop mode
  const assets::HeightField* buildings_;
  glm::vec3 campus_centre_enu_;
  LocomotionSettings settings_;
  bool turn_armed_ = true;  ///< snap turn re-arms when the stick returns near the centre
  bool was_aiming_ = false;
  std::optional<glm::vec3> target_;
  std::vector<glm::vec3> arc_;
  WorldGrab grab_;
  LocomotionMotion motion_;
};

}  // namespace wifixr::app
