// @brief Locomotion: stage-frame updates for each control.
#include "locomotion.hpp"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>

namespace wifixr::app {

Locomotion::Locomotion(const StageFrame& start, const assets::HeightField* buildings,
                       glm::vec3 campus_centre_enu, LocomotionSettings settings)
    : start_(start),
      stage_(start),
      buildings_(buildings),
      campus_centre_enu_(campus_centre_enu),
      settings_(settings) {}

StageFrame stage_facing(const StageFrame& current, glm::vec3 target, glm::vec3 head_stage, float head_yaw,
                        float distance_m) {
  StageFrame out = current;
  out.scale = 1.0f;
  const glm::quat R = out.R_enu_stage();
  glm::vec3 forward = R * glm::vec3(-std::sin(head_yaw), 0.0f, -std::cos(head_yaw));
  forward.z = 0.0f;
  forward = glm::length(forward) > 1e-6f ? glm::normalize(forward) : glm::vec3(0.0f, 1.0f, 0.0f);
  const glm::vec3 head_offset = R * glm::vec3(head_stage.x, 0.0f, head_stage.z);
  const glm::vec3 head_ground = glm::vec3(target.x, target.y, 0.0f) - distance_m * forward;
  out.origin_enu_m = glm::vec3(head_ground.x - head_offset.x, head_ground.y - head_offset.y, target.z);
  return out;
}

void Locomotion::jump_to(const StageFrame& stage, const std::optional<StageFrame>& walking) {
  stage_ = stage;
  saved_ = walking;
  arc_.clear();
  target_.reset();
}

void Locomotion::turn_about_head(float delta_rad, const glm::vec3& head_stage) {
  // Keep the head where it is on the campus while the world turns around it.
  const glm::vec3 head_enu = stage_.to_enu(XrVector3f{head_stage.x, head_stage.y, head_stage.z});
  stage_.yaw_rad += delta_rad;
  stage_.origin_enu_m = head_enu - stage_.R_enu_stage() * (head_stage * stage_.scale);
}

void Locomotion::trace_arc(const LocomotionInput& in) {
  arc_.clear();
  target_.reset();
  const glm::quat R = stage_.R_enu_stage();
  glm::vec3 p =
      stage_.to_enu(XrVector3f{in.aim_origin_stage.x, in.aim_origin_stage.y, in.aim_origin_stage.z});
  glm::vec3 v = R * glm::normalize(in.aim_direction_stage) * settings_.teleport_launch_mps;
  constexpr float kStep = 0.02f, kGravity = 9.81f;
  for (int i = 0; i < 400; ++i) {
    arc_.push_back(p);
    const glm::vec3 next = p + v * kStep;
    v.z -= kGravity * kStep;
    const float roof = buildings_ ? buildings_->height_at(next.x, next.y) : 0.0f;
    if (roof > 0.0f && next.z <= roof) return;  // hits a building (wall or roof): no valid target
    if (next.z <= 0.0f) {
      const float t = p.z / (p.z - next.z);  // where the segment crosses the ground
      const glm::vec3 ground = p + (next - p) * t;
      arc_.push_back(ground);
      target_ = glm::vec3(ground.x, ground.y, 0.0f);
      return;
    }
    p = next;
  }
}

void Locomotion::update(const LocomotionInput& in) {
  motion_ = {};
  if (in.reset_pressed) {
    stage_ = start_;
    saved_.reset();
  }
  if (in.tabletop_pressed) {
    if (saved_) {
      stage_ = *saved_;
      saved_.reset();
    } else {
      saved_ = stage_;
      stage_.scale = settings_.tabletop_factor;
      // The table stands in front of the head, at table height; the campus centre goes on it.
      const glm::vec3 forward(-std::sin(in.head_yaw_stage_rad), 0.0f, -std::cos(in.head_yaw_stage_rad));
      glm::vec3 table = in.head_stage + forward * settings_.table_distance_m;
      table.y = settings_.table_height_m;
      stage_.origin_enu_m = campus_centre_enu_ - stage_.R_enu_stage() * (table * stage_.scale);
    }
  }
  if (grab_.update(in.grab, stage_, 1.0f, settings_.tabletop_factor)) {
    arc_.clear();
    target_.reset();
    was_aiming_ = false;  // a teleport aimed before the grab does not fire on release
    return;
  }
  if (tabletop()) {  // the model on the table does not walk
    arc_.clear();
    target_.reset();
    was_aiming_ = in.teleport_aiming;
    return;
  }

  // Smooth walk along the head's horizontal heading.
  const float c = std::cos(in.head_yaw_stage_rad), s = std::sin(in.head_yaw_stage_rad);
  const glm::vec3 forward_stage(-s, 0.0f, -c), right_stage(c, 0.0f, -s);
  const glm::vec3 step_stage =
      (forward_stage * in.move.y + right_stage * in.move.x) * settings_.walk_speed_mps * in.dt_s;
  stage_.origin_enu_m += stage_.R_enu_stage() * (step_stage * stage_.scale);
  motion_.linear_mps = glm::length(in.move) * settings_.walk_speed_mps;

  // Turning: snap on a deflection past 0.7 (re-armed below 0.3), or smooth.
  if (settings_.smooth_turn) {
    turn_about_head(-in.turn.x * glm::radians(settings_.smooth_turn_deg_per_s) * in.dt_s, in.head_stage);
    motion_.angular_dps = std::abs(in.turn.x) * settings_.smooth_turn_deg_per_s;
  } else if (turn_armed_ && std::abs(in.turn.x) > 0.7f) {
    turn_about_head(
        in.turn.x > 0 ? -glm::radians(settings_.snap_turn_deg) : glm::radians(settings_.snap_turn_deg),
        in.head_stage);
    turn_armed_ = false;
  } else if (std::abs(in.turn.x) < 0.3f) {
    turn_armed_ = true;
  }

  // Fly up/down with the right stick's y; never below the ground.
  stage_.origin_enu_m.z = std::clamp(stage_.origin_enu_m.z + in.turn.y * settings_.fly_speed_mps * in.dt_s,
                                     0.0f, settings_.max_altitude_m);
  motion_.linear_mps += std::abs(in.turn.y) * settings_.fly_speed_mps;

  // Teleport: aim while held, jump on release to a valid ground spot (feet there, floor on the ground).
  if (in.teleport_aiming) {
    trace_arc(in);
  } else if (was_aiming_) {
    if (target_) {
      const glm::vec3 head_offset = stage_.R_enu_stage() * glm::vec3(in.head_stage.x, 0.0f, in.head_stage.z);
      stage_.scale = 1.0f;
      stage_.origin_enu_m = *target_ - head_offset;
      stage_.origin_enu_m.z = 0.0f;
      motion_.teleported = true;
    }
    arc_.clear();
    target_.reset();
  }
  was_aiming_ = in.teleport_aiming;
}

}  // namespace wifixr::app
